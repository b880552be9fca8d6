#include "effects/effect.hpp"

#include <algorithm>
#include <chrono>

#include "core/random.hpp"

namespace plume {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

Effect::Effect(std::string name, std::string type, BlendMode blend, EffectPlacement placement,
               std::vector<LayerBlueprint> layers, std::uint64_t seed)
    : name_(std::move(name)), type_(std::move(type)), blend_(blend), placement_(placement) {
  layers_.reserve(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    EffectLayer layer{std::move(layers[i]), random_bits(seed, i, 0), std::nullopt, std::nullopt};
    if (layer.blueprint.emitter) layer.schedule.emplace(*layer.blueprint.emitter);
    layers_.push_back(std::move(layer));
  }
}

Effect::Effect(std::string name, std::string type, EffectPlacement placement, ParticleSystem system)
    : name_(std::move(name)), type_(std::move(type)), placement_(placement) {
  EffectLayer layer;
  layer.blueprint.name = type_;
  layer.system.emplace(std::move(system));
  layers_.push_back(std::move(layer));
  peak_alive_ = alive();
  stage_ = Stage::running;
}

void Effect::measure_phases(bool on) {
  measuring_ = on;
  for (EffectLayer& layer : layers_) {
    if (layer.system) layer.system->measure_phases(on);
  }
}

void Effect::allocate(double t) {
  for (EffectLayer& layer : layers_) {
    layer.system.emplace(layer.blueprint.pool, layer.blueprint.model, t);
    layer.system->keep_deaths(layer.blueprint.death_burst.has_value());
    layer.system->measure_phases(measuring_);
  }
  stage_ = Stage::running;
}

void Effect::release() {
  for (EffectLayer& layer : layers_) {
    released_overflow_ += layer.system->pool().overflowed();
    released_particle_steps_ += layer.system->particle_steps();
    released_timings_ += layer.system->timings();
    layer.system.reset();
  }
  stage_ = Stage::finished;
}

// The emitters' share of [t, t + dt): the part of it inside [start, end), in the
// emitter's own time. New particles appear where the emitter is at the end of the step.
void Effect::emit(double t, double dt) {
  const double from = std::max(t, placement_.start) - placement_.start;
  const double to = std::min(t + dt, placement_.end) - placement_.start;
  const auto started = measuring_ ? Clock::now() : Clock::time_point{};
  for (EffectLayer& layer : layers_) {
    const LayerBlueprint& b = layer.blueprint;
    if (b.death_burst) {
      ParticleSystem& target = *layers_[b.burst_target].system;
      spawned_ += burst_deaths(*b.death_burst, layer.system->deaths(), target.pool(), layer.seed);
    }
    if (b.emitter && to > from) {
      const std::uint64_t due = layer.schedule->due(*b.emitter, from, to - from);
      const EmitterPlacement where{placement_.position_at(t + dt), placement_.velocity};
      spawned_ += spawn_particles(*b.emitter, layer.system->pool(), due, where, layer.seed);
    }
  }
  if (measuring_) emit_seconds_ += std::chrono::duration<double>(Clock::now() - started).count();
}

void Effect::step(Integrator method, double t, double dt) {
  if (stage_ == Stage::finished) return;
  if (stage_ == Stage::waiting) {
    if (t + dt <= placement_.start) return;
    allocate(t);
  }
  for (EffectLayer& layer : layers_) layer.system->step(method, dt);
  emit(t, dt);
  const std::size_t live = alive();
  peak_alive_ = std::max(peak_alive_, live);
  const bool emitting = t + dt < placement_.end;
  if (!emitting && live == 0) release();
}

std::size_t Effect::alive() const noexcept {
  std::size_t n = 0;
  for (const EffectLayer& layer : layers_) n += layer.system ? layer.system->pool().alive() : 0;
  return n;
}

std::size_t Effect::bytes() const noexcept {
  std::size_t n = 0;
  for (const EffectLayer& layer : layers_) n += layer.system ? layer.system->pool().bytes() : 0;
  return n;
}

std::uint64_t Effect::overflowed() const noexcept {
  std::uint64_t n = released_overflow_;
  for (const EffectLayer& layer : layers_) n += layer.system ? layer.system->pool().overflowed() : 0;
  return n;
}

std::uint64_t Effect::particle_steps() const noexcept {
  std::uint64_t n = released_particle_steps_;
  for (const EffectLayer& layer : layers_) n += layer.system ? layer.system->particle_steps() : 0;
  return n;
}

StepTimings Effect::timings() const noexcept {
  StepTimings total = released_timings_;
  for (const EffectLayer& layer : layers_) {
    if (layer.system) total += layer.system->timings();
  }
  return total;
}

}  // namespace plume
