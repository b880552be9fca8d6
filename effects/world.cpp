#include "effects/world.hpp"

#include <cmath>
#include <stdexcept>
#include <variant>

#include "core/pool_hash.hpp"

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

}  // namespace

World::World(Scene scene, WorldOptions options)
    : dt_(checked_dt(scene.dt)), integrator_(scene.integrator), arena_(arena_concurrency(options)) {
  effects_.reserve(scene.effects.size());
  for (const EffectDescription& description : scene.effects) {
    ParticleSystem system = std::visit(
        [&](const auto& kind) { return build_system(kind, scene.forces, scene.planes); }, description.kind);
    effects_.push_back(Effect{description.name, std::move(system)});
  }
}

void World::step() {
  arena_.execute([this] {
    for (Effect& effect : effects_) effect.system.step(integrator_, dt_);
  });
  ++steps_taken_;
  // Accumulated like each system's own clock, so the two always agree.
  time_ += dt_;
}

std::string World::state_hash() const {
  StateHash hash;
  for (const Effect& effect : effects_) hash_pool(effect.system.pool(), hash);
  return hash.hex();
}

}  // namespace plume
