#pragma once
// The interaction phase of a particle step: forces between particles (separation, flocking)
// act as one kick at the start of the step, v += h a(x, v), before the integrator takes the
// per-particle fields. This is Lie splitting, first order in h like the explicit methods
// themselves; for symplectic Euler it is exactly the kick the method would give the force.
//
// Phases, each over the whole pool, with a barrier after each (a particle's neighbours may be
// anywhere in it): build the neighbour grid at the largest radius; gather every force's
// acceleration into the particle's own slot; kick, and hold speeds to the flocking limit.
// Buffers are sized to the pool's capacity once, at construction.
//
// Every kReorderEvery kicks the pool is permuted into the grid's order (cells in order, each
// cell's particles by serial), so that the particles a visit reads are next to each other in
// every column, not scattered over the pool. The grid orders each cell by serial, not index,
// so the visits, and every particle's state, are the same with or without reordering.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/aligned_buffer.hpp"
#include "core/forces/interaction_force.hpp"
#include "core/forces/interaction_inputs.hpp"
#include "core/neighbours/neighbour_grid.hpp"
#include "core/particle_pool.hpp"

namespace plume {

class InteractionStep {
 public:
  // Pools are reordered only where `may_reorder`: nothing else holds particle indices (springs do).
  static constexpr unsigned kReorderEvery = 16;
  InteractionStep(std::size_t capacity, bool may_reorder);

  // Kicks the live particles of `pool` by h seconds of the forces between them.
  void kick(std::span<const InteractionForce> forces, ParticlePool& pool, float h);

 private:
  void gather(std::span<const InteractionForce> forces, const InteractionInputs& in);
  void apply(float h, float max_speed, ParticlePool& pool);

  NeighbourGrid grid_;
  AlignedBuffer<float> ax_, ay_, az_;
  bool may_reorder_;
  unsigned kicks_ = 0;
  AlignedBuffer<float> column_scratch_;           // capacity, for ParticlePool::permute
  AlignedBuffer<std::uint64_t> serial_scratch_;
};

}  // namespace plume
