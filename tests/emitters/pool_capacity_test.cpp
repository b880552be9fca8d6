// The sizing bounds hold: a pool sized by peak_live or peak_children never runs out while
// an emitter runs at its rate for many lifetimes.
#include "emitters/pool_capacity.hpp"

#include <gtest/gtest.h>

#include "systems/particle_system.hpp"

namespace plume {
namespace {

constexpr ColumnGroup kAll = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;

TEST(PoolCapacity, RateTimesLongestLifetimePlusBursts) {
  Emitter e;
  e.rate = 100.0;
  e.attributes.lifetime = {1.0f, 2.0f};
  e.bursts = {{0.0, 30}, {1.0, 20}};
  EXPECT_EQ(peak_live(e, 0.01), 201u + 1u + 50u);  // ceil(100 x 2.01) + 1 + 50
}

TEST(PoolCapacity, ChildrenOfEveryParentDyingWithinAChildsLife) {
  Emitter parent;
  parent.rate = 2.0;
  parent.attributes.lifetime = {1.0f, 1.5f};
  DeathBurst burst;
  burst.count = 10;
  burst.attributes.lifetime = {0.5f, 2.0f};
  // Parents dying within 2 + 0.01 s were spawned within 2.01 + 0.5 s: ceil(2 x 2.51) + 1 = 7.
  EXPECT_EQ(peak_children(parent, burst, 0.01), 70u);
}

TEST(PoolCapacity, AnEmitterRunningForManyLifetimesNeverOverflowsItsPool) {
  Emitter e;
  e.rate = 997.0;
  e.attributes.lifetime = {0.2f, 0.9f};
  const double dt = 1.0 / 240.0;
  ParticleSystem system({static_cast<std::size_t>(peak_live(e, dt)), kAll}, ParticleModel{});
  EmissionSchedule schedule(e);
  std::size_t most = 0;
  for (int i = 0; i < 240 * 5; ++i) {
    system.step(Integrator::symplectic_euler, dt);
    spawn_particles(e, system.pool(), schedule.due(e, i * dt, dt), {}, 3);
    most = std::max(most, system.pool().alive());
  }
  EXPECT_EQ(system.pool().overflowed(), 0u);
  EXPECT_GT(most, static_cast<std::size_t>(997.0 * 0.55 * 0.95));  // ~ rate x mean lifetime
}

}  // namespace
}  // namespace plume
