#pragma once
// Between the public API's plain Float3 and the Eigen vectors Plume computes with, and
// the one finiteness test of a Float3.
#include <cmath>

#include <plume/float3.hpp>

#include "core/vec3.hpp"

namespace plume {

inline Vec3f to_vec3f(const Float3& v) { return {v.x, v.y, v.z}; }
inline Float3 to_float3(const Vec3f& v) { return {v.x(), v.y(), v.z()}; }
inline bool finite(const Float3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace plume
