#pragma once
// Separation: a soft short-range repulsion that keeps particles about r apart.
//
// Each neighbour j closer than r pushes particle i away with a force that grows linearly from
// 0 at distance r to k when they touch:
//   f_i = k sum_{|x_ij| < r} (1 - |x_ij| / r) x_ij / |x_ij|,   x_ij = x_i - x_j,
// and a_i = f_i / m_i. Equal and opposite for every pair (momentum is kept), bounded (no
// stiffness blow-up as particles meet), and the overlap that supports a load w is
// w / k of r: a stiffness k of several times the weight a particle carries keeps a pile
// spaced close to r. Two particles on the same spot are split along x, the lower index
// going to -x, so the push never needs a direction it cannot compute.
// The kernel is core/forces/interaction_kernels.hpp's.

namespace plume {

struct Separation {
  float radius = 0.1f;      // m
  float stiffness = 10.0f;  // N, the push of two touching particles
};

}  // namespace plume
