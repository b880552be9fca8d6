#pragma once
// A collision plane as a host draws it: a point on it and its unit normal, the side the
// particles stay on.
#include <plume/float3.hpp>

namespace plume {

struct PlaneView {
  Float3 point{};
  Float3 normal{0.0f, 1.0f, 0.0f};
};

}  // namespace plume
