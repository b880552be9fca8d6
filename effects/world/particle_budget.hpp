#pragma once
// How many particles one effect may ask for, checked while the scene is read so that a
// typo such as an extra zero is reported instead of failing (or swapping) mid-build.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/particle_pool.hpp"

namespace plume {

// Spring ends and pool indices are 32-bit.
inline constexpr std::uint64_t kMaxParticlesPerEffect = 0xffffffffu;

// This machine's physical memory in bytes; 0 when it cannot be told.
std::uint64_t physical_memory_bytes();

// Bytes a pool with these column groups spends per particle, measured on a small pool so
// the estimate follows the pool's columns as they change.
double pool_bytes_per_particle(ColumnGroup groups);

// Why `count` particles do not fit, or nothing when they do:
//   "5000000000 particles need ~ 185 GB, more than this machine's 24 GB"
//   "5000000000 particles are more than the 4294967295 one effect can hold"
// A physical memory of 0 (unknown) skips the memory check.
std::optional<std::string> particle_count_problem(std::uint64_t count, ColumnGroup groups,
                                                  std::uint64_t physical_bytes);

}  // namespace plume
