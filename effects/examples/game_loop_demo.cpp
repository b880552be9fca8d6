#include "effects/examples/game_loop_demo.hpp"

#include <algorithm>
#include <cmath>

#include <plume/world.hpp>

namespace plume {
namespace {

// Snow: 10,500 flakes a second living 14-16 s, ~157,000 alive; the campfire: 20,000 flames
// a second living 0.4-0.9 s, ~13,000 alive. The snow's and the smoke's turbulence, eddies of
// 2 m and 1.5 m that flakes and smoke cross at about 1 m/s, is evaluated once a frame, every
// 4 steps, as a game would (core/forces/curl_noise.hpp: a kick of four steps' force).
const char* const kScene = R"({"fps": 60, "substeps": 4, "integrator": "symplectic_euler", "seed": 5,
  "effects": [
    {"type": "snow", "name": "snowfall", "position": [0, 12, 0], "rate": 10500, "max_particles": 180000,
     "turbulence_every": 4},
    {"type": "fire", "name": "campfire", "rate": 20000, "max_particles": 25000}]})";

constexpr float kOrbit = 8.0f;          // m: the smoking object's circle about the fire
constexpr float kOrbitSpeed = 0.5f;     // rad/s
constexpr std::size_t kShowEvery = 30;  // frames between fireworks launches

// A plume of ~15,000 particles: 3000 a second living 4-6 s.
EffectDescription smoke_plume() {
  EffectDescription smoke = describe_effect("smoke", "plume");
  smoke.set("rate", 3000).set("max_particles", 20000).set("turbulence_every", 4);
  return smoke;
}

// Each launch: 3 rockets in half a second, 2000 sparks each; ~7 shows overlap, ~40,000 sparks.
EffectDescription fireworks_show() {
  EffectDescription show = describe_effect("fireworks", "show");
  show.set("rate", 6).set("sparks", 2000).set("max_particles", 20000);
  return show;
}

WorldOptions demo_options(int threads, tbb::task_arena* arena) {
  WorldOptions options;
  options.threads = threads;
  options.arena = arena;
  options.particle_budget = 250000;
  options.rules = {{.effect = "show", .cull = CullPolicy::never, .max_instances = 10}};
  return options;
}

}  // namespace

GameLoopDemo::GameLoopDemo(int threads, tbb::task_arena* arena)
    : world_(parse_scene(kScene, "game_loop_demo"), demo_options(threads, arena)) {
  world_.prepare(smoke_plume());
  world_.prepare(fireworks_show());
  smoke_ = world_.trigger("plume", {kOrbit, 0.0f, 0.0f});
}

void GameLoopDemo::frame() {
  const auto t = static_cast<float>(static_cast<double>(frames_) * kFrameSeconds);
  Camera camera;
  const float view = 0.1f * t;
  camera.eye = {30.0f * std::sin(view), 6.0f, 30.0f * std::cos(view)};
  camera.target = {0.0f, 4.0f, 0.0f};
  world_.set_view(camera, 16.0f / 9.0f);

  const float a = kOrbitSpeed * t;
  world_.move(smoke_, {kOrbit * std::cos(a), 0.0f, kOrbit * std::sin(a)},
              {-kOrbit * kOrbitSpeed * std::sin(a), 0.0f, kOrbit * kOrbitSpeed * std::cos(a)});
  if (frames_ % kShowEvery == 0) {
    // Launch sites walk round a 20 m circle by the golden angle, never twice the same.
    const float site = static_cast<float>(frames_ / kShowEvery) * 2.39996323f;
    world_.trigger("show", {20.0f * std::cos(site), 0.0f, 20.0f * std::sin(site)}, {.duration = 0.5});
  }
  world_.advance(kFrameSeconds);
  ++frames_;
}

void GameLoopDemo::warm_up() {
  while (static_cast<double>(frames_) * kFrameSeconds < 16.0) frame();
}

double percentile(std::span<double> samples, double fraction) {
  if (samples.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(samples.size())));
  const auto nth = samples.begin() + static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, 1, samples.size()) - 1);
  std::nth_element(samples.begin(), nth, samples.end());
  return *nth;
}

}  // namespace plume
