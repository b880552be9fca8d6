#pragma once
// An emitter: where new particles appear (a spawn shape around the emitter's origin), how
// many (a continuous rate and bursts), how fast and which way (a velocity cone, plus a
// share of the emitter's own velocity), and what they are born as (spawn attributes).
//
// Spawning is serial and appends to the pool, so particle serials follow spawn order; every
// random number of a particle is random_unit(seed, serial, draw) (spawn_draw.hpp). The same
// seed thus gives the same particles whatever the thread count, and a particle's attributes
// do not depend on how many were spawned beside it.
#include <cstdint>
#include <vector>

#include "core/particle_pool.hpp"
#include "core/vec3.hpp"
#include "emitters/burst.hpp"
#include "emitters/emission_rate.hpp"
#include "emitters/spawn_attributes.hpp"
#include "emitters/spawn_shape.hpp"
#include "emitters/velocity_cone.hpp"

namespace plume {

struct Emitter {
  SpawnShape shape;
  double rate = 0.0;  // particles per second, >= 0
  std::vector<Burst> bursts;
  VelocityCone velocity;
  SpawnAttributes attributes;
};

// Where the emitter is when it spawns and how fast it moves (for inherited velocity).
struct EmitterPlacement {
  Vec3f origin{0.0f, 0.0f, 0.0f};
  Vec3f velocity{0.0f, 0.0f, 0.0f};
};

// Spawns up to `count` particles (as capacity allows; the pool counts the rest as
// overflow) and returns how many fitted. Writes every column the pool has.
std::size_t spawn_particles(const Emitter& emitter, ParticlePool& pool, std::uint64_t count,
                            const EmitterPlacement& placement, std::uint64_t seed);

// An emitter's clock: how many particles are due in each step of its life.
class EmissionSchedule {
 public:
  // The emitter's rate times rate_scale (>= 0); bursts are not scaled.
  explicit EmissionSchedule(const Emitter& emitter, double rate_scale = 1.0) : rate_(emitter.rate * rate_scale) {}

  // Particles due in [t, t + dt) of the emitter's own time (t = 0 at its start): the
  // rate's share, fractions carried over, plus the bursts timed in that interval.
  std::uint64_t due(const Emitter& emitter, double t, double dt) noexcept {
    return rate_.due(dt) + burst_count(emitter.bursts, t, t + dt);
  }

  // The clock's state, for checkpoints (bursts are timed by the effect's clock, not here).
  [[nodiscard]] const EmissionRate& rate() const noexcept { return rate_; }
  [[nodiscard]] EmissionRate& rate() noexcept { return rate_; }

 private:
  EmissionRate rate_;
};

}  // namespace plume
