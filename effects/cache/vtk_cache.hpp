#pragma once
// A cache frame as VTK XML PolyData (.vtp), which ParaView opens, and the .pvd collection
// that makes a sequence of them one time series. Each particle is a point and a vertex
// cell; point data: velocity (3), colour (4: red, green, blue, alpha), size, age, id
// (UInt64) and layer (UInt8), with the layer names and the time in the field data. Arrays
// are appended raw (little-endian, UInt64 byte counts), so the file is binary and compact.
#include <cstdio>
#include <string>
#include <vector>

#include "effects/cache/cache_frame.hpp"

namespace plume {

// Writes the whole file to `out`; errors stick to the stream (ferror) for the caller.
void write_vtp(const CacheFrame& frame, std::FILE* out);

// One entry of a .pvd collection: a frame file (relative to the .pvd) and its time.
struct PvdEntry {
  std::string file;
  double time = 0.0;
};

// Writes the collection listing `entries` in order.
void write_pvd(const std::vector<PvdEntry>& entries, std::FILE* out);

}  // namespace plume
