#include "emitters/rain_block.hpp"

#include <gtest/gtest.h>

namespace plume {
namespace {

TEST(RainBlock, PlacesParticlesOnTheW1Lattice) {
  ParticlePool pool({5000, {}});
  ASSERT_EQ(spawn_rain_block(pool, 5000), 5000u);
  const std::size_t i = 1234;  // i mod 1000 = 234, i mod 97 = 70, i div 1000 = 1
  EXPECT_FLOAT_EQ(pool.column(Attribute::px)[i], 234 * 0.1f - 50.0f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::py)[i], 1.0f + 70 * 0.1f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::pz)[i], 0.1f - 50.0f);
  EXPECT_EQ(pool.column(Attribute::vx)[i], static_cast<float>(1234 % 7 - 3));
  EXPECT_EQ(pool.column(Attribute::vy)[i], static_cast<float>(1234 % 11 - 5));
  EXPECT_EQ(pool.column(Attribute::vz)[i], static_cast<float>(1234 % 5 - 2));
  EXPECT_EQ(pool.column(Attribute::inverse_mass)[i], 1.0f);
}

TEST(RainBlock, StopsAtCapacity) {
  ParticlePool pool({10, {}});
  EXPECT_EQ(spawn_rain_block(pool, 25), 10u);
  EXPECT_EQ(pool.overflowed(), 15u);
}

}  // namespace
}  // namespace plume
