#include "core/pool_hash.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

namespace plume {

void hash_pool(const ParticlePool& pool, StateHash& hash) {
  std::vector<std::size_t> order(pool.alive());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const std::uint64_t* serial = pool.serial();
  std::sort(order.begin(), order.end(), [serial](std::size_t a, std::size_t b) { return serial[a] < serial[b]; });
  for (std::size_t i : order) {
    for (Attribute a : kStateAttributes) hash.add(pool.column(a)[i]);
  }
}

}  // namespace plume
