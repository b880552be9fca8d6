#pragma once
// World: a scene's effects, built and stepped together on the host's threads.
//
//   plume::World world(plume::load_scene("campfire.json"), {.threads = 2});
//   while (running) {
//     world.advance(frame_dt);   // fixed steps of the scene's dt, leftover time carried over
//     draw(world.effects());     // read-only views, valid until the next advance
//   }
//
// The World owns a tbb::task_arena of the requested size and runs every step inside it, so
// the host's choice of threads holds however the host itself is threaded. Results do not
// depend on the thread count: each effect's step is bit-identical at any count. Only the
// effects the scene lists are built, and each allocates its pools only once it starts.
#include <tbb/task_arena.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/integrator.hpp"
#include "effects/camera.hpp"
#include "effects/effect.hpp"
#include "effects/scene.hpp"
#include "effects/world_options.hpp"

namespace plume {

class World {
 public:
  // Builds the effects the scene lists, in its order. Throws std::invalid_argument for
  // threads outside [0, kMaxThreads], max_steps_per_advance below 1, or a dt that is not a
  // positive finite number.
  explicit World(Scene scene, WorldOptions options = {});

  // One fixed step of the scene's dt, with the scene's integrator, for every effect.
  void step();
  // Advances by frame_dt seconds of the host's time in fixed steps of dt: the time owed is
  // carried from call to call, so over many frames the world keeps pace exactly. At most
  // max_steps_per_advance steps run per call; time owed beyond them is dropped and counted
  // in dropped_time(). Returns the steps taken.
  std::size_t advance(double frame_dt);

  [[nodiscard]] std::size_t steps_taken() const noexcept { return steps_taken_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] double fps() const noexcept { return fps_; }
  [[nodiscard]] Integrator integrator() const noexcept { return integrator_; }
  [[nodiscard]] const Camera& camera() const noexcept { return camera_; }
  [[nodiscard]] std::span<const Effect> effects() const noexcept { return effects_; }
  [[nodiscard]] const tbb::task_arena& arena() const noexcept { return arena_; }
  // Time owed by advance() that is not yet stepped (less than dt), and time dropped.
  [[nodiscard]] double pending_time() const noexcept { return pending_; }
  [[nodiscard]] double dropped_time() const noexcept { return dropped_; }
  // Bytes held by every allocated pool.
  [[nodiscard]] std::size_t bytes() const noexcept;

  // Sixteen hex digits over every live particle of every effect, in scene order and then
  // layer order (hash_pool).
  [[nodiscard]] std::string state_hash() const;

 private:
  double dt_;
  double fps_;
  Integrator integrator_;
  Camera camera_;
  int max_steps_per_advance_;
  tbb::task_arena arena_;
  std::vector<Effect> effects_;
  std::size_t steps_taken_ = 0;
  double time_ = 0.0;
  double pending_ = 0.0;
  double dropped_ = 0.0;
};

}  // namespace plume
