#pragma once
// A Vec3f in a checkpoint: its three floats, x y z, as ByteWriter writes floats.
#include "core/vec3.hpp"
#include "effects/checkpoint/byte_stream.hpp"

namespace plume {

inline void put_vec3(ByteWriter& out, const Vec3f& v) { out.floats({v.data(), 3}); }
inline void get_vec3(ByteReader& in, Vec3f& v) { in.floats({v.data(), 3}); }

}  // namespace plume
