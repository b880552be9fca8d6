#include "effects/world/effect.hpp"

#include <algorithm>
#include <limits>

#include "core/random.hpp"
#include "systems/phase_timer.hpp"

namespace plume {

Effect::Effect(std::string name, std::string type, BlendMode blend, EffectPlacement placement,
               std::vector<LayerBlueprint> layers, std::uint64_t seed)
    : name_(std::move(name)), type_(std::move(type)), blend_(blend), placement_(placement),
      anchor_time_(placement.start) {
  layers_.reserve(layers.size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    EffectLayer layer{std::move(layers[i]), random_bits(seed, i, 0), std::nullopt, std::nullopt};
    if (layer.blueprint.emitter) layer.schedule.emplace(*layer.blueprint.emitter);
    layers_.push_back(std::move(layer));
  }
}

Effect::Effect(std::string name, std::string type, EffectPlacement placement, ParticleSystem system)
    : name_(std::move(name)), type_(std::move(type)), placement_(placement), anchor_time_(placement.start) {
  EffectLayer layer;
  layer.blueprint.name = type_;
  layer.system.emplace(std::move(system));
  layers_.push_back(std::move(layer));
  fixed_set_ = true;
  peak_alive_ = alive();
  stage_ = Stage::running;
}

void Effect::measure_phases(bool on) {
  measuring_ = on;
  for (EffectLayer& layer : layers_) {
    if (layer.system) layer.system->measure_phases(on);
  }
}

void Effect::guard_steps(const GuardLimits& limits) {
  guard_ = limits;
  for (EffectLayer& layer : layers_) {
    if (layer.system) layer.system->set_guard(limits);
  }
}

void Effect::report_contacts(std::size_t budget) {
  reported_contacts_ = budget;
  for (EffectLayer& layer : layers_) {
    if (layer.system) keep_contacts(layer);
  }
}

// A layer keeps impacts for its "on_collision" and for the host, the larger budget of the two.
void Effect::keep_contacts(EffectLayer& layer) const {
  const LayerBlueprint& b = layer.blueprint;
  if (!b.reaction && reported_contacts_ == 0) return;
  if (layer.system->colliders().empty() && layer.system->model().planes.empty()) return;
  layer.system->keep_contacts(std::max(b.contact_budget, reported_contacts_), b.reaction.value_or(ContactReaction{}));
}

void Effect::allocate() {
  for (EffectLayer& layer : layers_) {
    layer.system.emplace(layer.blueprint.pool, layer.blueprint.model, time_);
    layer.system->keep_deaths(layer.blueprint.death_burst.has_value());
    keep_contacts(layer);
    layer.system->measure_phases(measuring_);
    if (guard_) layer.system->set_guard(*guard_);
  }
  stage_ = Stage::running;
}

void Effect::release() {
  stage_ = Stage::finished;
  if (reusable_) return;
  for (EffectLayer& layer : layers_) {
    released_overflow_ += layer.system->pool().overflowed();
    released_particle_steps_ += layer.system->particle_steps();
    released_timings_ += layer.system->timings();
    layer.system.reset();
  }
}

void Effect::make_reusable() {
  if (reusable_ || fixed_set_) return;
  reusable_ = true;
  allocate();
  stage_ = Stage::finished;
}

void Effect::restart(const EffectPlacement& placement, double t, std::uint64_t seed, float rate_scale) {
  placement_ = placement;
  anchor_time_ = placement.start;
  time_ = t;
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    EffectLayer& layer = layers_[i];
    layer.seed = random_bits(seed, i, 0);
    if (layer.blueprint.emitter) layer.schedule.emplace(*layer.blueprint.emitter, rate_scale);
    layer.system->restart(t);
  }
  stage_ = t < placement.start ? Stage::waiting : Stage::running;
}

void Effect::stop() {
  if (stage_ == Stage::finished) return;
  placement_.end = std::min(placement_.end, std::max(time_, placement_.start));
  if (stage_ == Stage::waiting || fixed_set_ || alive() == 0) release();
}

void Effect::halt() {
  if (stage_ == Stage::finished) return;
  for (EffectLayer& layer : layers_) {
    if (layer.system) layer.system->pool().clear();
  }
  release();
}

void Effect::move(Vec3f position, Vec3f velocity) {
  placement_.position = position;
  placement_.velocity = velocity;
  anchor_time_ = std::max(time_, placement_.start);
}

void Effect::place_collider(std::size_t i, const Vec3f& centre, const Eigen::Matrix3f& turn, const Vec3f& velocity) {
  for (EffectLayer& layer : layers_) {
    ColliderSet& blueprint = layer.blueprint.model.colliders;
    if (i < blueprint.colliders().size()) {
      blueprint.place(i, centre, turn, velocity);
      blueprint.settle();
    }
    if (layer.system && i < layer.system->colliders().colliders().size()) {
      layer.system->colliders().place(i, centre, turn, velocity);
    }
  }
}

// A layer that steps moves its own copy; one that does not (waiting, finished, or not yet
// allocated: its blueprint) is put where the scene's copy is.
void Effect::follow_collider(std::size_t i, const Collider& now) {
  for (EffectLayer& layer : layers_) {
    if (layer.system && stage_ == Stage::running) continue;
    ColliderSet& set = layer.system ? layer.system->colliders() : layer.blueprint.model.colliders;
    // A jump the host placed is kept: the layer makes it when it steps.
    if (i < set.colliders().size()) {
      set.restore_pose(i, now.shape, now.velocity, now.angular_velocity, set.placed(i));
    }
  }
}

void Effect::cap_particles(std::size_t most) {
  if (fixed_set_ || layers_.front().system) return;  // built as it is, or allocated already
  std::size_t total = 0;
  for (const EffectLayer& layer : layers_) total += layer.blueprint.pool.capacity;
  if (total <= most) return;
  // Each layer keeps its share of the whole: capacity_i * most / total, rounded down.
  for (EffectLayer& layer : layers_) {
    const double share = static_cast<double>(layer.blueprint.pool.capacity) * static_cast<double>(most);
    layer.blueprint.pool.capacity = static_cast<std::size_t>(share / static_cast<double>(total));
  }
}

Vec3f Effect::emitter_position_at(double t) const noexcept {
  return placement_.position + placement_.velocity * static_cast<float>(t - anchor_time_);
}

// The share of `due` the budget allows; the rest is counted as left out.
std::uint64_t Effect::take(std::uint64_t due, std::uint64_t& allowance) noexcept {
  const std::uint64_t granted = std::min(due, allowance);
  budget_limited_ += due - granted;
  return granted;
}

// The emitters' share of [t, t + dt): the part of it inside [start, end), in the
// emitter's own time. New particles appear where the emitter is at the end of the step.
void Effect::emit(double dt, std::uint64_t& allowance) {
  const double t = time_;
  const double from = std::max(t, placement_.start) - placement_.start;
  const double to = std::min(t + dt, placement_.end) - placement_.start;
  timed(measuring_ ? &emit_seconds_ : nullptr, [&] {
    for (EffectLayer& layer : layers_) {
      const LayerBlueprint& b = layer.blueprint;
      if (b.death_burst) {
        ParticleSystem& target = *layers_[b.burst_target].system;
        const std::span<const ParticleDeath> deaths = layer.system->deaths();
        const std::uint64_t asked = static_cast<std::uint64_t>(deaths.size()) * b.death_burst->count;
        const std::uint64_t spawned = burst_deaths(*b.death_burst, deaths, target.pool(), layer.seed, take(asked, allowance));
        allowance -= std::min(allowance, spawned);
        spawned_ += spawned;
      }
      if (b.impact_burst) {
        ParticleSystem& target = *layers_[b.impact_target].system;
        const std::span<const ContactEvent> impacts = layer.system->contacts();
        std::uint64_t asked = 0;
        for (const ContactEvent& impact : impacts) asked += impact.speed >= b.impact_burst->min_speed ? b.impact_burst->count : 0;
        // The children's own layer's stream: it has no emitter of its own to share it with.
        const std::uint64_t spawned = burst_impacts(*b.impact_burst, impacts, target.pool(), layers_[b.impact_target].seed,
                                                    take(asked, allowance));
        allowance -= std::min(allowance, spawned);
        spawned_ += spawned;
      }
      if (b.emitter && to > from) {
        const std::uint64_t due = take(layer.schedule->due(*b.emitter, from, to - from), allowance);
        const EmitterPlacement where{emitter_position_at(t + dt), placement_.velocity};
        const std::size_t spawned = spawn_particles(*b.emitter, layer.system->pool(), due, where, layer.seed);
        allowance -= std::min<std::uint64_t>(allowance, spawned);
        spawned_ += spawned;
      }
    }
  });
}

void Effect::step(Integrator method, double dt) {
  std::uint64_t unlimited = std::numeric_limits<std::uint64_t>::max();
  step(method, dt, unlimited);
}

void Effect::step(Integrator method, double dt, std::uint64_t& allowance, StepLook look) {
  if (stage_ == Stage::finished) return;
  if (stage_ == Stage::waiting) {
    if (time_ + dt <= placement_.start) {
      time_ += dt;
      return;
    }
    if (!layers_.front().system) allocate();
    stage_ = Stage::running;
  }
  for (EffectLayer& layer : layers_) layer.system->step(method, dt, look);
  emit(dt, allowance);
  time_ += dt;
  const std::size_t live = alive();
  peak_alive_ = std::max(peak_alive_, live);
  const bool emitting = time_ < placement_.end;
  if (!emitting && live == 0) release();
}

void Effect::apply_look() {
  for (EffectLayer& layer : layers_) {
    if (layer.system) layer.system->apply_look();
  }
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
