#pragma once
// The math vocabulary at Plume's interfaces: Eigen's fixed-size vectors. Hot loops work on
// raw float columns instead; these describe parameters (a gravity vector, a plane normal).
#include <Eigen/Core>

namespace plume {

using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;

}  // namespace plume
