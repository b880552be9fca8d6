#pragma once
// The numerical guard: after each step, a cheap scan of a pool's live particles for a state
// that is no longer a number, or has run away (a position or speed beyond any the effect
// could reach), and what most likely caused it.
//
// The scan reads the position and velocity columns once, in parallel blocks; the fault it
// reports is the lowest-index bad particle, so the report is the same at any thread count.
// A system told the limits (ParticleSystem::set_guard) checks each tile at the end of its
// step, while the tile is in cache, so the scan after the step only reads what the step did
// not check (particles emitted since) unless the step saw a bad one.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/integrator.hpp"
#include "core/particle_pool.hpp"
#include "core/particle_span.hpp"
#include "core/vec3.hpp"
#include "systems/particle_model.hpp"

namespace plume {

// Beyond these a particle has run away. Floats hold positions to a millimetre up to ~16 km,
// so a million metres is far past any effect; a hundred kilometres a second past any speed.
struct GuardLimits {
  float max_position = 1.0e6f;  // m, largest |x|, |y| or |z|
  float max_speed = 1.0e5f;     // m/s, largest |vx|, |vy| or |vz|
};

struct FaultyParticle {
  std::size_t index = 0;  // in the pool when found
  std::uint64_t serial = 0;
  Vec3f position{0.0f, 0.0f, 0.0f};
  Vec3f velocity{0.0f, 0.0f, 0.0f};
  [[nodiscard]] bool finite() const noexcept { return position.allFinite() && velocity.allFinite(); }
};

// Whether any of the particles has a position or velocity that is not finite or is beyond
// the limits: a branch-free pass the compiler vectorises.
[[nodiscard]] bool any_beyond(const ParticleSpan& particles, const GuardLimits& limits) noexcept;

// The lowest-index live particle from `from` on whose position or velocity is not finite or
// beyond the limits, if any: with `from` the particles already known within them.
std::optional<FaultyParticle> first_fault(const ParticlePool& pool, const GuardLimits& limits, std::size_t from = 0);

// Removes every such particle (and compacts the pool); returns how many.
std::size_t remove_faults(ParticlePool& pool, const GuardLimits& limits);

// The likely cause, for the report. An explicit step of size h on dx/dt = -lambda x stays
// bounded only for h < 2 / lambda; the model's fastest rate lambda is its stiffest spring's
// angular frequency w = sqrt(k (1/m_a + 1/m_b)) or damping c (1/m_a + 1/m_b), or its
// strongest drag k / m. E.g.
//   "the step 0.0167 s is beyond the explicit limit h < 2/w = 0.002 s of spring 12 (k = 10000 N/m,
//    w = 1000 1/s): use \"integrator\": \"implicit_euler\", or a step below 0.002 s (more substeps)"
std::string fault_cause(const ParticleModel& model, const ParticlePool& pool, Integrator method, double h);

}  // namespace plume
