#pragma once
// SphFluid: a liquid as particles, by weakly compressible SPH (Monaghan 1994; Becker and
// Teschner 2007).
//
// Each particle carries mass m; density, pressure and acceleration are sums over the
// neighbours within the kernel's support 2h (systems/fluid/sph_kernel.hpp, h = spacing):
//   rho_i = sum_j m W(r_ij)
//   p_i   = max(0, B ((rho_i / rho_0)^7 - 1)),  B = rho_0 c^2 / 7         (Tait; no tension)
//   a_i   = g - sum_j m (p_i / rho_i^2 + p_j / rho_j^2 + Pi_ij) grad_i W_ij
//             + sum_j m 2 mu / (rho_i rho_j) (x_ij . grad_i W_ij) / (r_ij^2 + 0.01 h^2) v_ij
// with Monaghan's artificial viscosity Pi_ij = -alpha c h mu_ij / rho_ij-bar,
// mu_ij = (v_ij . x_ij) / (r_ij^2 + 0.01 h^2) for approaching pairs (0 otherwise), and Morris'
// (1997) laminar viscosity for the dynamic viscosity mu. The sound speed c defaults to ten
// times the fastest free-fall speed, sqrt(2 g H) over the block's height H, so density
// varies by about 1% (the Mach number squared).
//
// Planes are mirrors (Takeda et al. 1994): a particle within 2h of a plane also sees the
// mirror images of the particles near its own image, with their density and pressure and
// their velocities mirrored (free slip). So a particle at the wall has a full kernel, sits at
// rest density, and is pushed back by its images' pressure. A particle that still ends a
// substep behind a plane is put back on it without normal velocity.
//
// A substep is kick-drift (symplectic Euler) and must resolve sound: dt <= 0.3 h / c, and
// dt <= 0.125 h^2 rho_0 / mu for the viscosity, dt <= 0.25 sqrt(h / |g|) for gravity.
// step(h) takes as many equal substeps as that needs, a number fixed by h alone.
//
// Phases of a substep, each over the whole fluid with a barrier after it: build the neighbour
// grid; density and pressure (a gather); acceleration (a gather); kick, drift and planes.
// Every gather sums a particle's neighbours into its own slot in the grid's fixed order, so
// the fluid is bit-identical at any thread count.
#include <cstddef>
#include <span>
#include <vector>

#include "core/aligned_buffer.hpp"
#include "core/neighbours/neighbour_grid.hpp"
#include "core/particle_pool.hpp"
#include "core/plane_collider.hpp"
#include "systems/fluid/fluid_parameters.hpp"
#include "systems/fluid/sph_kernel.hpp"

namespace plume {

// The fluid's method over a pool it does not own (a ParticleSystem's, whose step hands over
// to it when the model has a fluid): the pool's positions, velocities and masses are the
// fluid's state.
class SphFluid {
 public:
  // A fluid of at most `capacity` particles, bounded by the planes. Throws as
  // fluid_particle_count does, and for a rest density, viscosity or sound speed out of range.
  SphFluid(const FluidParameters& parameters, std::vector<Plane> planes, std::size_t capacity);

  // Spawns the block's particles into `pool`, at rest.
  void fill(ParticlePool& pool) const;

  [[nodiscard]] const FluidParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] float particle_mass() const noexcept { return mass_; }
  [[nodiscard]] float sound_speed() const noexcept { return sound_speed_; }
  // The longest substep the method stays stable at (the limits above).
  [[nodiscard]] double max_stable_step() const noexcept { return max_step_; }
  // Substeps step(h) takes.
  [[nodiscard]] int substeps(double h) const noexcept;

  // Advances the pool's particles by h in substeps(h) equal substeps. Runs in the caller's
  // task arena.
  void step(ParticlePool& pool, double h);

  // Each particle's density and pressure as of the last substep's start.
  [[nodiscard]] std::span<const float> density() const noexcept { return {density_.data(), n_}; }
  [[nodiscard]] std::span<const float> pressure() const noexcept { return {pressure_.data(), n_}; }
  // Neighbour pairs the last substep's gathers visited (one pass), for throughput counters.
  [[nodiscard]] std::size_t last_pairs() const noexcept;

 private:
  void substep(ParticlePool& pool, float dt);
  void find_density(const ParticlePool& pool);
  void find_acceleration(const ParticlePool& pool);
  void advance(ParticlePool& pool, float dt);
  // Calls visit(j, D, V) for the mirror image of every particle j near particle i's image in
  // each plane within the support: D its displacement from i, V its (mirrored) velocity.
  template <class Visit>
  void for_each_image(const ParticlePool& pool, std::size_t i, Visit&& visit) const;

  FluidParameters parameters_;
  std::vector<Plane> planes_;
  CubicSplineKernel kernel_;
  float mass_ = 0.0f;
  float sound_speed_ = 0.0f;
  float stiffness_ = 0.0f;  // B
  double max_step_ = 0.0;
  std::size_t n_ = 0;  // particles the last substep saw
  NeighbourGrid grid_;
  AlignedBuffer<float> density_, pressure_, ax_, ay_, az_;
  AlignedBuffer<std::uint32_t> pairs_;  // per particle, neighbours met in the density pass
};

}  // namespace plume
