#include "core/colliders/height_field.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// Off the rectangle: so far above that no contact is ever found.
constexpr float kFar = 1e30f;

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
  // One division for the normal's three components (the resting particles on a terrain ask
  // for several normals a step).
  const float rise = 1.0f / std::sqrt(1.0f + dy_dx * dy_dx + dy_dz * dy_dz);
  const Vec3f normal(-dy_dx * rise, rise, -dy_dz * rise);
  return {(p.y() - (f.origin.y() + f.height * g)) * rise, normal};
}

namespace {

// Clips t in [enter, leave] to where p + t d lies in [0, extent]; false if nowhere.
bool clip_to(float p, float d, float extent, float& enter, float& leave) noexcept {
  if (d == 0.0f) return p >= 0.0f && p <= extent;
  const float t0 = (0.0f - p) / d, t1 = (extent - p) / d;
  enter = std::max(enter, std::min(t0, t1));
  leave = std::min(leave, std::max(t0, t1));
  return enter <= leave;
}

// The first t in [ta, tb] at which y(t) - surface(t) = C + B t + A t^2 falls below zero,
// given that it is not below at ta, or kNoHit. Within one cell the bilinear height along a
// straight step is quadratic in t, so the crossing is a root: where f descends through zero,
// the smaller root for A > 0 and the larger for A < 0 (the stable form of the formula).
float first_descent(float A, float B, float C, float ta, float tb) noexcept {
  float root = kNoHit;
  if (A == 0.0f) {
    if (B < 0.0f) root = -C / B;
  } else {
    const float discriminant = B * B - 4.0f * A * C;
    if (discriminant >= 0.0f) {
      const float q = -0.5f * (B + std::copysign(std::sqrt(discriminant), B));
      if (q != 0.0f) {
        const float r1 = std::min(q / A, C / q), r2 = std::max(q / A, C / q);
        root = A > 0.0f ? r1 : r2;
      }
    }
  }
  if (root >= ta && root <= tb) return root;
  // Rounding can put the root of a crossing the cell does hold just past its ends.
  const float end = C + tb * (B + tb * A);
  if (end < 0.0f) return std::clamp(root, ta, tb);
  return kNoHit;
}

}  // namespace

float segment_entry(const HeightField& f, const Vec3f& p0, const Vec3f& s) noexcept {
  // In cell units across the grid: u along x, v along z.
  const std::size_t cells_x = f.columns - 1, cells_z = f.rows - 1;
  const float per_x = static_cast<float>(cells_x) / f.size_x, per_z = static_cast<float>(cells_z) / f.size_z;
  const float u0 = (p0.x() - f.origin.x()) * per_x, v0 = (p0.z() - f.origin.z()) * per_z;
  const float du = s.x() * per_x, dv = s.z() * per_z;
  const float y0 = p0.y() - f.origin.y();
  // Over cell (i, j) from ta on, y - surface = C + B t + A t^2 (g = g00 + a fu + b fv + c fu fv
  // with fu = pu + t du and fv = pv + t dv across the cell): a step under the surface where it
  // comes over the cell enters at ta, else at the first descent through zero before tb.
  const auto entry_over_cell = [&](std::size_t i, std::size_t j, float ta, float tb) {
    const float* row0 = f.grey->data() + j * f.columns + i;
    const float* row1 = row0 + f.columns;
    const float a = row0[1] - row0[0], b = row1[0] - row0[0], c = row0[0] - row0[1] - row1[0] + row1[1];
    const float pu = u0 - static_cast<float>(i), pv = v0 - static_cast<float>(j);
    const float h = f.height;
    const float C = y0 - h * (row0[0] + a * pu + b * pv + c * pu * pv);
    const float B = s.y() - h * (a * du + b * dv + c * (pu * dv + pv * du));
    const float A = -h * c * du * dv;
    if (C + ta * (B + ta * A) < 0.0f) return ta;
    return first_descent(A, B, C, ta, tb);
  };
  // Most steps, short beside a cell, stay over one: the whole step is its one stretch. (A step
  // that ends on the grid's far edge, or leaves it, takes the walk below.)
  const float u_low = std::floor(std::min(u0, u0 + du)), v_low = std::floor(std::min(v0, v0 + dv));
  if (u_low >= 0.0f && v_low >= 0.0f && u_low < static_cast<float>(cells_x) && v_low < static_cast<float>(cells_z) &&
      std::max(u0, u0 + du) <= u_low + 1.0f && std::max(v0, v0 + dv) <= v_low + 1.0f) {
    const float t = entry_over_cell(static_cast<std::size_t>(u_low), static_cast<std::size_t>(v_low), 0.0f, 1.0f);
    return t <= 1.0f ? t : kNoHit;
  }
  float ta = 0.0f, t_out = 1.0f;
  if (!clip_to(u0, du, static_cast<float>(cells_x), ta, t_out) ||
      !clip_to(v0, dv, static_cast<float>(cells_z), ta, t_out)) {
    return kNoHit;
  }
  // The cells the step passes over, in order (Amanatides and Woo's grid walk), each with
  // the stretch [ta, tb] of the step above it.
  const auto cell_at = [](float w, float dw, std::size_t last) {
    float c = std::floor(w);
    if (dw < 0.0f && c == w) c -= 1.0f;  // on an edge, heading into the cell below it
    // In this order a NaN gives cell 0 (std::max(0, NaN) is 0): such a step walks to the edge
    // of the grid without a hit.
    return static_cast<std::size_t>(std::min(static_cast<float>(last), std::max(0.0f, c)));
  };
  std::size_t i = cell_at(u0 + ta * du, du, cells_x - 1), j = cell_at(v0 + ta * dv, dv, cells_z - 1);
  const auto next_edge = [](std::size_t c, float w0, float dw) {
    if (dw == 0.0f) return kNoHit;
    return (static_cast<float>(dw > 0.0f ? c + 1 : c) - w0) / dw;
  };
  float next_u = next_edge(i, u0, du), next_v = next_edge(j, v0, dv);
  for (;;) {
    const float tb = std::min({next_u, next_v, t_out});
    const float t = entry_over_cell(i, j, ta, tb);
    if (t <= 1.0f) return t;
    if (tb >= t_out) return kNoHit;
    // Into the next cell, across the edge met first.
    if (next_u <= next_v) {
      if (du > 0.0f ? i + 1 == cells_x : i == 0) return kNoHit;
      i = du > 0.0f ? i + 1 : i - 1;
      next_u = next_edge(i, u0, du);
    } else {
      if (dv > 0.0f ? j + 1 == cells_z : j == 0) return kNoHit;
      j = dv > 0.0f ? j + 1 : j - 1;
      next_v = next_edge(j, v0, dv);
    }
    ta = tb;
  }
}

Aabb bounds(const HeightField& f) noexcept {
  const auto [lowest, highest] = std::minmax_element(f.grey->begin(), f.grey->end());
  const float y0 = f.origin.y() + f.height * std::min(*lowest, *highest);
  const float y1 = f.origin.y() + f.height * std::max(*lowest, *highest);
  // The solid reaches down without end; the broad phase needs only where its surface can be
  // met, with a step's worth below it for particles already under it.
  return {Vec3f(f.origin.x(), y0 - 1.0f, f.origin.z()), Vec3f(f.origin.x() + f.size_x, y1, f.origin.z() + f.size_z)};
}

Aabb bounds_within(const HeightField& f, float reach, const Aabb& region) noexcept {
  // The samples of the cells under the region, clamped to the grid (the region may reach
  // without end).
  const float cells_x = static_cast<float>(f.columns - 1), cells_z = static_cast<float>(f.rows - 1);
  const float per_x = cells_x / f.size_x, per_z = cells_z / f.size_z;
  const auto sample = [](float w, float last) { return static_cast<std::size_t>(std::clamp(w, 0.0f, last)); };
  const std::size_t i0 = sample(std::floor((region.lo.x() - f.origin.x()) * per_x), cells_x);
  const std::size_t i1 = sample(std::ceil((region.hi.x() - f.origin.x()) * per_x), cells_x);
  const std::size_t j0 = sample(std::floor((region.lo.z() - f.origin.z()) * per_z), cells_z);
  const std::size_t j1 = sample(std::ceil((region.hi.z() - f.origin.z()) * per_z), cells_z);
  float lowest = 1.0f, highest = 0.0f, steepest_u = 0.0f, steepest_v = 0.0f;
  for (std::size_t j = j0; j <= j1; ++j) {
    const float* row = f.grey->data() + j * f.columns;
    for (std::size_t i = i0; i <= i1; ++i) {
      lowest = std::min(lowest, row[i]);
      highest = std::max(highest, row[i]);
      if (i < i1) steepest_u = std::max(steepest_u, std::abs(row[i + 1] - row[i]));
      if (j < j1) steepest_v = std::max(steepest_v, std::abs(row[i + f.columns] - row[i]));
    }
  }
  // A bilinear patch's slope is a blend of its edges' differences, so none over the region
  // is steeper than these; distance = height above * n_y, so within `reach` of the surface
  // is at most reach / n_y = reach sqrt(1 + slope^2) above it.
  const float dy_dx = std::abs(f.height) * steepest_u * per_x, dy_dz = std::abs(f.height) * steepest_v * per_z;
  const float above = reach * std::sqrt(1.0f + dy_dx * dy_dx + dy_dz * dy_dz);
  const float a = f.origin.y() + f.height * lowest, b = f.origin.y() + f.height * highest;
  Aabb within = region;
  within.lo.y() = std::max(region.lo.y(), std::min(a, b) - 1.0f - reach);
  within.hi.y() = std::min(region.hi.y(), std::max(a, b) + above);
  return within;
}

}  // namespace plume
