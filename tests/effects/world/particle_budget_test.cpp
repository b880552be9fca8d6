#include <gtest/gtest.h>

#include "effects/world/particle_budget.hpp"

namespace plume {
namespace {

TEST(EffectsParticleBudget, BytesPerParticleFollowTheColumns) {
  // Position, velocity and inverse mass floats, a 64-bit serial and a dying flag.
  EXPECT_EQ(pool_bytes_per_particle(ColumnGroup{}), 7 * 4 + 8 + 1);
  EXPECT_EQ(pool_bytes_per_particle(ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size), 14 * 4 + 8 + 1);
}

TEST(EffectsParticleBudget, ThisMachineHasSomeMemory) { EXPECT_GT(physical_memory_bytes(), 1u << 20); }

TEST(EffectsParticleBudget, CountsBeyondPhysicalMemoryAreRefusedWithTheEstimate) {
  const std::uint64_t machine = 24'000'000'000u;
  EXPECT_EQ(particle_count_problem(5'000'000'000u, ColumnGroup{}, machine),
            "5000000000 particles need ~ 185 GB, more than this machine's 24 GB");
  EXPECT_EQ(particle_count_problem(100'000'000u, ColumnGroup{}, 1'000'000'000u),
            "100000000 particles need ~ 3.7 GB, more than this machine's 1.0 GB");
  EXPECT_EQ(particle_count_problem(1'000'000u, ColumnGroup{}, machine), std::nullopt);
}

TEST(EffectsParticleBudget, CountsBeyond32BitIndicesAreRefused) {
  const std::uint64_t huge_machine = 1'000'000'000'000'000u;
  EXPECT_EQ(particle_count_problem(kMaxParticlesPerEffect, ColumnGroup{}, huge_machine), std::nullopt);
  EXPECT_EQ(particle_count_problem(kMaxParticlesPerEffect + 1, ColumnGroup{}, huge_machine),
            "4294967296 particles are more than the 4294967295 one effect can hold");
  // Unknown memory (0) leaves only the index limit.
  EXPECT_EQ(particle_count_problem(18446744073709551615u, ColumnGroup{}, 0),
            "18446744073709551615 particles are more than the 4294967295 one effect can hold");
}

}  // namespace
}  // namespace plume
