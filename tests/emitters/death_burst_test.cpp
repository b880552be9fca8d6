// A death bursts into exactly its configured count of children, at the parent's position,
// flying out in an even shell plus a share of the parent's velocity, in one colour.
#include "emitters/death_burst.hpp"

#include <gtest/gtest.h>

#include <set>

namespace plume {
namespace {

constexpr ColumnGroup kAll = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;

DeathBurst shell(std::uint32_t count) {
  DeathBurst b;
  b.count = count;
  b.speed = {5.0f, 5.0f};
  b.inherit = 0.5f;
  b.palette = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  b.attributes.lifetime = {1.0f, 2.0f};
  return b;
}

Vec3f velocity(const ParticlePool& p, std::size_t i) {
  return {p.column(Attribute::vx)[i], p.column(Attribute::vy)[i], p.column(Attribute::vz)[i]};
}

TEST(DeathBurst, EachDeathBurstsIntoExactlyItsCount) {
  const ParticleDeath deaths[] = {{1, 20, 3, 0, 4, 0, 17}, {-5, 15, 0, 2, 0, 0, 18}};
  ParticlePool sparks({1000, kAll});
  EXPECT_EQ(burst_deaths(shell(150), deaths, sparks, 9), 300u);
  ASSERT_EQ(sparks.alive(), 300u);
  for (std::size_t i = 0; i < 300; ++i) {
    const ParticleDeath& parent = deaths[i / 150];
    ASSERT_EQ(sparks.column(Attribute::px)[i], parent.x);
    ASSERT_EQ(sparks.column(Attribute::py)[i], parent.y);
    ASSERT_EQ(sparks.column(Attribute::pz)[i], parent.z);
    // v = s d + k v_parent with |d| = 1 and s = 5.
    const Vec3f own = velocity(sparks, i) - 0.5f * Vec3f(parent.vx, parent.vy, parent.vz);
    ASSERT_NEAR(own.norm(), 5.0f, 1e-4f);
  }
}

TEST(DeathBurst, TheShellIsEvenAndOneColourPerBurst) {
  const ParticleDeath still[] = {{0, 0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 0, 2}, {0, 0, 0, 0, 0, 0, 3}};
  ParticlePool sparks({3000, kAll});
  burst_deaths(shell(1000), still, sparks, 4);
  for (std::size_t b = 0; b < 3; ++b) {
    Vec3f mean = Vec3f::Zero();
    std::set<float> reds;
    for (std::size_t i = b * 1000; i < (b + 1) * 1000; ++i) {
      mean += velocity(sparks, i) / 1000.0f;
      reds.insert(sparks.column(Attribute::red)[i] + 2 * sparks.column(Attribute::green)[i]);
    }
    EXPECT_LT(mean.norm(), 0.05f) << "an even shell has no net velocity";
    EXPECT_EQ(reds.size(), 1u) << "one colour per burst";
  }
}

TEST(DeathBurst, AFullPoolTakesWhatFitsAndCountsTheRest) {
  const ParticleDeath deaths[] = {{0, 0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 0, 0, 2}};
  ParticlePool sparks({150, kAll});
  EXPECT_EQ(burst_deaths(shell(100), deaths, sparks, 4), 150u);
  EXPECT_EQ(sparks.overflowed(), 50u);
}

}  // namespace
}  // namespace plume
