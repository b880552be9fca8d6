#include "effects/world/particle_budget.hpp"

#include <unistd.h>

#include <cstdio>

namespace plume {
namespace {

std::string gigabytes(double bytes) {
  char text[32];
  const double gb = bytes / 1e9;
  std::snprintf(text, sizeof text, gb >= 10.0 ? "%.0f GB" : "%.1f GB", gb);
  return text;
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

double pool_bytes_per_particle(ColumnGroup groups) {
  // A multiple of every column's cache-line padding, so the padding does not count.
  constexpr std::size_t kSample = 1024;
  const ParticlePool sample(PoolDescription{kSample, groups});
  return static_cast<double>(sample.bytes()) / static_cast<double>(kSample);
}

std::optional<std::string> particle_count_problem(std::uint64_t count, ColumnGroup groups,
                                                  std::uint64_t physical_bytes) {
  // In double: count times bytes per particle may not fit 64 bits.
  const double needed = static_cast<double>(count) * pool_bytes_per_particle(groups);
  if (physical_bytes != 0 && needed > static_cast<double>(physical_bytes)) {
    return std::to_string(count) + " particles need ~ " + gigabytes(needed) + ", more than this machine's " +
           gigabytes(static_cast<double>(physical_bytes));
  }
  if (count > kMaxParticlesPerEffect) {
    return std::to_string(count) + " particles are more than the " + std::to_string(kMaxParticlesPerEffect) +
           " one effect can hold";
  }
  return std::nullopt;
}

}  // namespace plume
