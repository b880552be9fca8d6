#pragma once
// Three floats: a point or a vector at Plume's public interface (positions, velocities,
// camera placement). Plain data, so a host converts to and from its own maths types with
// a brace initialiser: plume::Float3{p.x, p.y, p.z}.
namespace plume {

struct Float3 {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;

  friend constexpr bool operator==(const Float3&, const Float3&) = default;
};

}  // namespace plume
