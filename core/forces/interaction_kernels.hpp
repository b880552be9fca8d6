#pragma once
// The gathers of the forces between particles (core/forces/interaction_force.hpp): each sums
// what particle i's neighbours in the grid do to it, in the grid's fixed order, into an
// acceleration of its own. The maths is beside each force's parameters.
#include <cmath>
#include <cstddef>

#include "core/forces/flocking.hpp"
#include "core/forces/interaction_inputs.hpp"
#include "core/forces/separation.hpp"
#include "core/neighbours/neighbour_grid.hpp"

namespace plume {

[[nodiscard]] inline Acceleration gather(const Separation& f, std::size_t i, std::size_t slot, const NeighbourGrid& grid,
                                      const InteractionInputs& in) {
  const float r2_max = f.radius * f.radius, inv_r = 1.0f / f.radius;
  float fx = 0.0f, fy = 0.0f, fz = 0.0f;
  grid.for_each_neighbour(slot, [&](std::size_t j, float dx, float dy, float dz, float r2) {
    if (!(r2 < r2_max)) return;
    if (r2 == 0.0f) {  // coincident: push apart along x, the younger one way (by serial, not index)
      fx += in.serial[j] > in.serial[i] ? -f.stiffness : f.stiffness;
      return;
    }
    const float d = std::sqrt(r2);
    // (1 - d / r) x_ij / d, with x_ij = -(dx, dy, dz).
    const float push = f.stiffness * (1.0f - d * inv_r) / d;
    fx -= push * dx;
    fy -= push * dy;
    fz -= push * dz;
  });
  const float w = in.inverse_mass[i];
  return {fx * w, fy * w, fz * w};
}

[[nodiscard]] inline Acceleration gather(const Flocking& f, std::size_t i, std::size_t slot, const NeighbourGrid& grid,
                                      const InteractionInputs& in) {
  if (in.inverse_mass[i] == 0.0f) return {};
  const float r2_max = f.radius * f.radius;
  float sx = 0.0f, sy = 0.0f, sz = 0.0f;  // sum of x_ij / |x_ij|^2
  float ux = 0.0f, uy = 0.0f, uz = 0.0f;  // sum of v_j
  float cx = 0.0f, cy = 0.0f, cz = 0.0f;  // sum of x_j - x_i
  float count = 0.0f;
  grid.for_each_neighbour(slot, [&](std::size_t j, float dx, float dy, float dz, float r2) {
    if (!(r2 < r2_max)) return;
    if (r2 > 0.0f) {
      const float inv = 1.0f / r2;
      sx -= dx * inv;
      sy -= dy * inv;
      sz -= dz * inv;
    }
    ux += in.vx[j];
    uy += in.vy[j];
    uz += in.vz[j];
    cx += dx;
    cy += dy;
    cz += dz;
    count += 1.0f;
  });
  if (count == 0.0f) return {};
  const float inv_n = 1.0f / count;
  return {f.separation * sx + f.alignment * (ux * inv_n - in.vx[i]) + f.cohesion * cx * inv_n,
          f.separation * sy + f.alignment * (uy * inv_n - in.vy[i]) + f.cohesion * cy * inv_n,
          f.separation * sz + f.alignment * (uz * inv_n - in.vz[i]) + f.cohesion * cz * inv_n};
}

}  // namespace plume
