#pragma once
// A cache frame as binary PLY (little-endian), the format Blender imports as a point
// cloud: one vertex per particle with float x y z, vx vy vz, red green blue alpha (0..1),
// size (m), age (s), a double id (the spawn serial; exact below 2^53) and a uchar layer,
// whose names the header's comments give ("comment layer 0 sparks").
#include <cstdio>

#include "effects/cache/cache_frame.hpp"

namespace plume {

// Writes the whole file to `out`; errors stick to the stream (ferror) for the caller.
void write_ply(const CacheFrame& frame, std::FILE* out);

}  // namespace plume
