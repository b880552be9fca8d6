#include "core/plane_collider.hpp"

#include <algorithm>
#include <cmath>

namespace plume {

std::size_t collide(const Plane& plane, const CollisionSpan& s) noexcept {
  const float nx = plane.normal.x(), ny = plane.normal.y(), nz = plane.normal.z();
  const float px = plane.point.x(), py = plane.point.y(), pz = plane.point.z();
  const float eps = plane.epsilon;
  std::size_t touched = 0;
  for (std::size_t i = 0; i < s.n; ++i) {
    const float d0 = (s.x0[i] - px) * nx + (s.y0[i] - py) * ny + (s.z0[i] - pz) * nz;
    if (d0 < -eps) continue;  // inside the solid from the start
    const float d = (s.x[i] - px) * nx + (s.y[i] - py) * ny + (s.z[i] - pz) * nz;
    if (d >= eps) continue;
    ++touched;
    if (d < 0.0f) {  // behind the plane: project back onto it
      s.x[i] -= d * nx;
      s.y[i] -= d * ny;
      s.z[i] -= d * nz;
    }
    const float vn = s.vx[i] * nx + s.vy[i] * ny + s.vz[i] * nz;
    if (vn >= 0.0f) continue;  // leaving the plane already
    float tx = s.vx[i] - vn * nx, ty = s.vy[i] - vn * ny, tz = s.vz[i] - vn * nz;
    // Rounding leaves a zeroed normal speed a few ulps off zero on tilted planes.
    const float vn0 = s.vx0[i] * nx + s.vy0[i] * ny + s.vz0[i] * nz;
    const bool resting = d0 < eps && vn0 > -1e-6f;
    const float bounce = resting ? 0.0f : plane.restitution;
    if (plane.friction > 0.0f) {
      const float tangential = std::sqrt(tx * tx + ty * ty + tz * tz);
      const float impulse = (1.0f + bounce) * -vn;
      const float keep = tangential > 0.0f ? std::max(0.0f, 1.0f - plane.friction * impulse / tangential) : 0.0f;
      tx *= keep;
      ty *= keep;
      tz *= keep;
    }
    s.vx[i] = tx - bounce * vn * nx;
    s.vy[i] = ty - bounce * vn * ny;
    s.vz[i] = tz - bounce * vn * nz;
  }
  return touched;
}

}  // namespace plume
