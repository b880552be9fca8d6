#include "emitters/rain_block.hpp"

namespace plume {

std::size_t spawn_rain_block(ParticlePool& pool, std::size_t count) {
  const SpawnRange range = pool.spawn(count);
  float* x = pool.column(Attribute::px) + range.first;
  float* y = pool.column(Attribute::py) + range.first;
  float* z = pool.column(Attribute::pz) + range.first;
  float* vx = pool.column(Attribute::vx) + range.first;
  float* vy = pool.column(Attribute::vy) + range.first;
  float* vz = pool.column(Attribute::vz) + range.first;
  for (std::size_t i = 0; i < range.count; ++i) {
    x[i] = static_cast<float>(i % 1000) * 0.1f - 50.0f;
    y[i] = 1.0f + static_cast<float>(i % 97) * 0.1f;
    z[i] = static_cast<float>((i / 1000) % 1000) * 0.1f - 50.0f;
    vx[i] = static_cast<float>(static_cast<int>(i % 7) - 3);
    vy[i] = static_cast<float>(static_cast<int>(i % 11) - 5);
    vz[i] = static_cast<float>(static_cast<int>(i % 5) - 2);
  }
  return range.count;
}

}  // namespace plume
