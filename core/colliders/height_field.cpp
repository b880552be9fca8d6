#include "core/colliders/height_field.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// Off the rectangle: so far above that no contact is ever found.
constexpr float kFar = 1e30f;
constexpr int kMostMarchSteps = 64;
constexpr int kBisections = 24;

// Where (x, z) falls on the grid: cell (i, j) and the fractions (fu, fv) across it.
struct GridPoint {
  std::size_t i, j;
  float fu, fv;
};

bool locate(const HeightField& f, float x, float z, GridPoint& at) noexcept {
  const float cells_x = static_cast<float>(f.columns - 1), cells_z = static_cast<float>(f.rows - 1);
  const float u = (x - f.origin.x()) / f.size_x * cells_x;
  const float v = (z - f.origin.z()) / f.size_z * cells_z;
  if (!(u >= 0.0f && u <= cells_x && v >= 0.0f && v <= cells_z)) return false;
  at.i = std::min(static_cast<std::size_t>(u), f.columns - 2);
  at.j = std::min(static_cast<std::size_t>(v), f.rows - 2);
  at.fu = u - static_cast<float>(at.i);
  at.fv = v - static_cast<float>(at.j);
  return true;
}

// Below the surface, with no normal: the march's test, a bilinear lookup and no more.
bool below(const HeightField& f, const Vec3f& p) noexcept {
  GridPoint at;
  if (!locate(f, p.x(), p.z(), at)) return false;
  const float* row0 = f.grey->data() + at.j * f.columns + at.i;
  const float* row1 = row0 + f.columns;
  const float g = (row0[0] * (1.0f - at.fu) + row0[1] * at.fu) * (1.0f - at.fv) +
                  (row1[0] * (1.0f - at.fu) + row1[1] * at.fu) * at.fv;
  return p.y() < f.origin.y() + f.height * g;
}

}  // namespace

SurfaceDistance surface_distance(const HeightField& f, const Vec3f& p) noexcept {
  GridPoint at;
  if (!locate(f, p.x(), p.z(), at)) return {kFar, {0.0f, 1.0f, 0.0f}};
  const float cells_x = static_cast<float>(f.columns - 1), cells_z = static_cast<float>(f.rows - 1);
  const float fu = at.fu, fv = at.fv;
  const float* row0 = f.grey->data() + at.j * f.columns + at.i;
  const float* row1 = row0 + f.columns;
  const float g00 = row0[0], g10 = row0[1], g01 = row1[0], g11 = row1[1];
  const float g = (g00 * (1.0f - fu) + g10 * fu) * (1.0f - fv) + (g01 * (1.0f - fu) + g11 * fu) * fv;
  // The bilinear patch's slopes, in metres of height per metre.
  const float dg_du = (g10 - g00) * (1.0f - fv) + (g11 - g01) * fv;
  const float dg_dv = (g01 - g00) * (1.0f - fu) + (g11 - g10) * fu;
  const float dy_dx = f.height * dg_du * cells_x / f.size_x;
  const float dy_dz = f.height * dg_dv * cells_z / f.size_z;
  const Vec3f normal = Vec3f(-dy_dx, 1.0f, -dy_dz).normalized();
  return {(p.y() - (f.origin.y() + f.height * g)) * normal.y(), normal};
}

float segment_entry(const HeightField& f, const Vec3f& p0, const Vec3f& s) noexcept {
  const auto below_at = [&](float t) { return below(f, p0 + t * s); };
  if (below_at(0.0f)) return 0.0f;
  const float cell_x = f.size_x / static_cast<float>(f.columns - 1);
  const float cell_z = f.size_z / static_cast<float>(f.rows - 1);
  const float cells_crossed = std::max(std::abs(s.x()) / cell_x, std::abs(s.z()) / cell_z);
  const int steps = std::clamp(static_cast<int>(std::ceil(cells_crossed)), 1, kMostMarchSteps);
  float previous = 0.0f;
  for (int k = 1; k <= steps; ++k) {
    const float t = static_cast<float>(k) / static_cast<float>(steps);
    if (below_at(t)) {
      float above = previous, under = t;
      for (int b = 0; b < kBisections; ++b) {
        const float middle = 0.5f * (above + under);
        (below_at(middle) ? under : above) = middle;
      }
      return under;
    }
    previous = t;
  }
  return kNoHit;
}

Aabb bounds(const HeightField& f) noexcept {
  const auto [lowest, highest] = std::minmax_element(f.grey->begin(), f.grey->end());
  const float y0 = f.origin.y() + f.height * std::min(*lowest, *highest);
  const float y1 = f.origin.y() + f.height * std::max(*lowest, *highest);
  // The solid reaches down without end; the broad phase needs only where its surface can be
  // met, with a step's worth below it for particles already under it.
  return {Vec3f(f.origin.x(), y0 - 1.0f, f.origin.z()), Vec3f(f.origin.x() + f.size_x, y1, f.origin.z() + f.size_z)};
}

}  // namespace plume
