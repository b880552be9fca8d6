#pragma once
// A pool in a checkpoint: its capacity and columns (to check that the scene built the same
// pool), its counts (alive, next serial, overflow), then each column it has over the live
// particles, in Attribute order, and the serials. Dead slots are not kept: a spawn writes
// every column of the particles it hands out.
#include "core/particle_pool.hpp"
#include "effects/checkpoint/byte_stream.hpp"

namespace plume {

void save_pool(const ParticlePool& pool, ByteWriter& out);
// Throws CheckpointError when the checkpoint's pool is not the one `pool` was built as.
void restore_pool(ParticlePool& pool, ByteReader& in);

}  // namespace plume
