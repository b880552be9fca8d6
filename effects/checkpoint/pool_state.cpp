#include "effects/checkpoint/pool_state.hpp"

#include <string>

#include "effects/checkpoint/checkpoint_error.hpp"

namespace plume {
namespace {

// Bit a: the pool has Attribute a.
std::uint32_t column_mask(const ParticlePool& pool) {
  std::uint32_t mask = 0;
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    if (pool.has(static_cast<Attribute>(a))) mask |= 1u << a;
  }
  return mask;
}

}  // namespace

void save_pool(const ParticlePool& pool, ByteWriter& out) {
  out.u64(pool.capacity());
  out.u32(column_mask(pool));
  out.u64(pool.alive());
  out.u64(pool.next_serial());
  out.u64(pool.overflowed());
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    const auto attribute = static_cast<Attribute>(a);
    if (pool.has(attribute)) out.floats(pool.live(attribute));
  }
  out.u64s({pool.serial(), pool.alive()});
}

void restore_pool(ParticlePool& pool, ByteReader& in) {
  const std::uint64_t capacity = in.u64();
  const std::uint32_t mask = in.u32();
  if (capacity != pool.capacity() || mask != column_mask(pool)) {
    throw CheckpointError("a pool of " + std::to_string(capacity) + " particles where the scene builds one of " +
                          std::to_string(pool.capacity()) + " (or other columns): not this scene's state");
  }
  const std::uint64_t alive = in.u64();
  const std::uint64_t next_serial = in.u64();
  const std::uint64_t overflowed = in.u64();
  if (alive > capacity) throw CheckpointError("a pool holding more particles than it has room for (damaged)");
  const auto n = static_cast<std::size_t>(alive);
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    const auto attribute = static_cast<Attribute>(a);
    if (pool.has(attribute)) in.floats({pool.column(attribute), n});
  }
  in.u64s({pool.serial(), n});
  pool.restore_counts(n, next_serial, overflowed);
}

}  // namespace plume
