// Buoyancy lifts hot (young) particles and fades as they cool.
#include "core/forces/buoyancy.hpp"

#include <gtest/gtest.h>

#include "core/forces/force_field.hpp"

namespace plume {
namespace {

Vec3f lift_on(const Buoyancy& b, float mass, const float* age) {
  float x[3] = {0, 0, 0}, v[3] = {0, 0, 0}, f[3] = {0, 0, 0};
  accumulate(ForceField{b}, ParticleBlock{1, &x[0], &x[1], &x[2], &v[0], &v[1], &v[2], &mass, &f[0], &f[1], &f[2], age},
             0.0, 0);
  return {f[0], f[1], f[2]};
}

TEST(Buoyancy, LiftHalvesAfterOneCoolingTime) {
  const Buoyancy b{{0, 1, 0}, 3.0f, 2.0f};
  const float newborn = 0.0f, cooled = 2.0f, cold = 6.0f;
  EXPECT_EQ(lift_on(b, 2.0f, &newborn), Vec3f(0, 6, 0));  // f = m b
  EXPECT_FLOAT_EQ(lift_on(b, 2.0f, &cooled).y(), 3.0f);
  EXPECT_FLOAT_EQ(lift_on(b, 2.0f, &cold).y(), 1.5f);
}

TEST(Buoyancy, PoolsWithoutAgesGetTheFullLiftAlongUp) {
  const Buoyancy b{{1, 0, 0}, 2.0f, 0.5f};
  EXPECT_EQ(lift_on(b, 1.5f, nullptr), Vec3f(3, 0, 0));
  EXPECT_EQ(lift_on(b, 0.0f, nullptr), Vec3f::Zero());  // pinned
}

}  // namespace
}  // namespace plume
