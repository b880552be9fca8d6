#pragma once
// A cache frame as binary PLY (little-endian), the format Blender imports as a point
// cloud: one vertex per particle with float x y z, vx vy vz, red green blue alpha (0..1),
// size (m), age (s), a double id (the spawn serial; exact below 2^53), a uchar layer,
// whose names the header's comments give ("comment layer 0 sparks"), and a uint
// pool_index (the particle's place in its layer's pool, the order Plume draws in). The
// header's comments also carry the step and time, the steps between cached frames, the
// run's fingerprint and a checksum (FNV-1a 64) of the particles' bytes, so that `plume render --from-cache` can check what it reads.
#include <cstdio>
#include <filesystem>

#include "effects/cache/cache_frame.hpp"

namespace plume {

// Writes the whole file to `out`; errors stick to the stream (ferror) for the caller.
void write_ply(const CacheFrame& frame, std::FILE* out);

// Reads a file write_ply wrote into `frame` (its columns' memory reused). Throws
// CacheError naming `path` for a missing, truncated or corrupt file, or one of another
// layout.
void read_ply(const std::filesystem::path& path, CacheFrame& frame);

}  // namespace plume
