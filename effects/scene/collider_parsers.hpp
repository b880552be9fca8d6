#pragma once
// Reading colliders, the same in a scene's top-level "colliders" (every effect collides with
// them, after the planes) and in a particles effect's own:
//   {"type": "sphere", "centre": [x, y, z], "radius": r}
//   {"type": "box", "centre": [...], "half_extents": [...], "rotation": [ax, ay, az, degrees]}
//   {"type": "capsule", "a": [...], "b": [...], "radius": r}
//   {"type": "heightfield", "image": "terrain.png", "origin": [...], "size": [sx, sz], "height": h}
//     an 8- or 16-bit grey PNG beside the scene file, its columns along x and rows along z
//     from the origin; y = origin.y + h * grey (core/colliders/height_field.hpp)
//   {"type": "sdf", "file": "shape.vdb", "grid": "surface"}
//     a float level set in an OpenVDB file beside the scene file, solid where phi < 0, in the
//     file's world frame (core/colliders/level_set.hpp, effects/scene/level_set_file.hpp)
// each with "name", "restitution" (0.5), "friction" (0), "epsilon" (0.001), "inside" (false:
// true keeps particles in), "kill" (false: true removes those that touch it), "velocity" and
// "angular_velocity" (rad/s about the centre; [0, 0, 0]). Radii are positive, half extents
// non-negative, a rotation's axis non-zero.
#include <vector>

#include "core/colliders/collider.hpp"
#include "effects/scene/json_reader.hpp"

namespace plume {

std::vector<Collider> parse_colliders(const JsonNode& array);

}  // namespace plume
