#pragma once
// Whether a sphere can be seen by a camera: inside the cone that holds the view frustum and
// no farther than a distance.
#include <plume/camera.hpp>

#include "core/vec3.hpp"

namespace plume {

// The camera's frustum, for a width / height `aspect`, fits in the cone about its view axis
// whose half-angle a has tan a = tan(fov / 2) sqrt(1 + aspect^2) (the frustum's corner ray).
// A sphere of `radius` about `centre` is in view when some of it is in that cone and within
// `max_distance` of the eye.
bool sphere_in_view(const Camera& camera, float aspect, Vec3f centre, float radius, float max_distance);

}  // namespace plume
