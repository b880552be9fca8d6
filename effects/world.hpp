#pragma once
// World: a scene's effects, built and stepped together on the host's threads.
//
//   plume::World world(plume::load_scene("rain.json"), {.threads = 2});
//   for (int i = 0; i < 240; ++i) world.step();
//   std::puts(world.state_hash().c_str());
//
// The World owns a tbb::task_arena of the requested size and runs every step inside it, so
// the host's choice of threads holds however the host itself is threaded. Results do not
// depend on the thread count: each effect's step is bit-identical at any count.
#include <tbb/task_arena.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/integrator.hpp"
#include "effects/scene.hpp"
#include "effects/world_options.hpp"
#include "systems/particle_system.hpp"

namespace plume {

struct Effect {
  std::string name;
  ParticleSystem system;
};

class World {
 public:
  // Builds the effects the scene lists, in its order. Throws std::invalid_argument for
  // threads outside [0, kMaxThreads] or a dt that is not a positive finite number.
  explicit World(Scene scene, WorldOptions options = {});

  // One fixed step of the scene's dt, with the scene's integrator, for every effect.
  void step();

  [[nodiscard]] std::size_t steps_taken() const noexcept { return steps_taken_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] Integrator integrator() const noexcept { return integrator_; }
  [[nodiscard]] std::span<const Effect> effects() const noexcept { return effects_; }
  [[nodiscard]] const tbb::task_arena& arena() const noexcept { return arena_; }

  // Sixteen hex digits over every effect's live particles, in scene order (hash_pool).
  [[nodiscard]] std::string state_hash() const;

 private:
  double dt_;
  Integrator integrator_;
  tbb::task_arena arena_;
  std::vector<Effect> effects_;
  std::size_t steps_taken_ = 0;
  double time_ = 0.0;
};

}  // namespace plume
