#pragma once
// The game loop of workload W5 and of the plume_game_loop example: about 200,000 live
// particles in four effects, advanced in 60 Hz frames the way a game embeds Plume.
//   - snowfall over the whole scene and a campfire, listed in the scene;
//   - a smoke plume triggered once and moved every frame, following an object circling the fire;
//   - a fireworks show triggered every half second at a new place (instances reused);
//   - a camera circling the scene, set every frame, so culling follows it.
// Everything the host does goes through the public World API; nothing is allocated per
// frame once every fireworks instance has run.
#include <cstddef>
#include <span>

#include <plume/world.hpp>

namespace plume {

class GameLoopDemo {
 public:
  static constexpr double kFrameSeconds = 1.0 / 60.0;

  // The World runs in options' threads or arena; the rest of options is the demo's.
  explicit GameLoopDemo(int threads, tbb::task_arena* arena = nullptr);

  // One frame: the camera, the triggers and moves, then World::advance.
  void frame();
  // Frames until the snow has filled the sky and every fireworks instance has run (16 s).
  void warm_up();

  [[nodiscard]] const World& world() const noexcept { return world_; }
  [[nodiscard]] std::size_t frames() const noexcept { return frames_; }

 private:
  World world_;
  EffectHandle smoke_;
  std::size_t frames_ = 0;
};

// The value below which `fraction` of the samples fall (nearest rank); reorders them.
double percentile(std::span<double> samples, double fraction);

}  // namespace plume
