#pragma once
// A cache frame as OpenVDB points, the format Houdini reads as a packed point cloud: one
// PointDataGrid per layer, named after it, with Houdini's attribute names: P, v, Cd
// (red green blue), Alpha, pscale (Plume's size, m), age (s) and id (the spawn serial,
// int64); the grids carry the effect, step and time as metadata.
//
// Positions are stored uncompressed (NullCodec) in voxels whose size is a power of two, so
// index = world * 2^-k and the offset from the voxel centre are exact in float, and
// OpenVDB's own reader gives back every position to the bit.
#include <string>

#include "effects/cache/cache_frame.hpp"

namespace plume {

// Writes the file at `path` (the caller renames it into place). Throws std::runtime_error
// with OpenVDB's message when it cannot be written.
void write_vdb(const CacheFrame& frame, const std::string& path);

}  // namespace plume
