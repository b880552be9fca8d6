#include "effects/world.hpp"

#include <cmath>
#include <stdexcept>

#include "core/pool_hash.hpp"
#include "effects/effect_builder.hpp"

namespace plume {
namespace {

int arena_concurrency(const WorldOptions& options) {
  if (options.threads < 0 || options.threads > kMaxThreads) {
    throw std::invalid_argument("World threads must be in [0, " + std::to_string(kMaxThreads) + "], got " +
                                std::to_string(options.threads));
  }
  return options.threads == 0 ? tbb::task_arena::automatic : options.threads;
}

double checked_dt(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("World dt must be a positive number of seconds, got " + std::to_string(dt));
  }
  return dt;
}

int checked_step_cap(int cap) {
  if (cap < 1) throw std::invalid_argument("World max_steps_per_advance must be at least 1, got " + std::to_string(cap));
  return cap;
}

// A frame that is a whole number of steps computes as a whisker less (1/60 over 1/240 is
// 3.9999999999999996); owing that whisker would put each frame's last step off a frame.
constexpr double kStepTolerance = 1e-9;

}  // namespace

World::World(Scene scene, WorldOptions options)
    : dt_(checked_dt(scene.dt)), fps_(scene.fps), integrator_(scene.integrator), camera_(scene.camera),
      max_steps_per_advance_(checked_step_cap(options.max_steps_per_advance)),
      arena_(arena_concurrency(options)) {
  const SceneContext context{scene.forces, scene.planes, dt_, scene.seed};
  effects_.reserve(scene.effects.size());
  for (const EffectDescription& description : scene.effects) {
    effects_.push_back(build_effect(description, context));
    effects_.back().measure_phases(options.measure_phases);
  }
}

void World::step() {
  arena_.execute([this] {
    for (Effect& effect : effects_) effect.step(integrator_, time_, dt_);
  });
  ++steps_taken_;
  // Accumulated like each system's own clock, so the two always agree.
  time_ += dt_;
}

std::size_t World::advance(double frame_dt) {
  if (!(std::isfinite(frame_dt) && frame_dt >= 0.0)) {
    throw std::invalid_argument("World::advance needs a non-negative frame time, got " + std::to_string(frame_dt));
  }
  pending_ += frame_dt;
  const double owed = std::floor(pending_ / dt_ + kStepTolerance);
  const auto cap = static_cast<double>(max_steps_per_advance_);
  const std::size_t steps = static_cast<std::size_t>(std::min(owed, cap));
  for (std::size_t i = 0; i < steps; ++i) step();
  pending_ = std::max(0.0, pending_ - static_cast<double>(steps) * dt_);
  if (owed > cap) {
    // Keep the fraction of a step owed; drop the whole steps beyond the cap.
    const double dropped = (owed - cap) * dt_;
    dropped_ += dropped;
    pending_ = std::max(0.0, pending_ - dropped);
  }
  return steps;
}

std::size_t World::bytes() const noexcept {
  std::size_t n = 0;
  for (const Effect& effect : effects_) n += effect.bytes();
  return n;
}

std::string World::state_hash() const {
  StateHash hash;
  for (const Effect& effect : effects_) {
    for (const EffectLayer& layer : effect.layers()) {
      if (layer.system) hash_pool(layer.system->pool(), hash);
    }
  }
  return hash.hex();
}

}  // namespace plume
