#include "effects/world/world_impl.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <plume/scene_error.hpp>

#include "core/pool_hash.hpp"
#include "effects/presets/effect_builder.hpp"
#include "effects/presets/effect_types.hpp"
#include "effects/scene/float3_conversion.hpp"
#include "effects/world/camera_view.hpp"
#include "effects/world/pool_view.hpp"
#include "effects/world/step_clock.hpp"
#include "systems/mechanical_energy.hpp"
#include "systems/numerical_guard.hpp"

namespace plume {
namespace {

void check_threads(const WorldOptions& options) {
  if (options.threads < 0 || options.threads > kMaxThreads) {
    throw std::invalid_argument("World threads must be in [0, " + std::to_string(kMaxThreads) + "], got " +
                                std::to_string(options.threads));
  }
  if (options.arena != nullptr && options.threads != 0) {
    throw std::invalid_argument("World takes threads or the host's arena, not both");
  }
}

double checked_dt(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("World dt must be a positive number of seconds, got " + std::to_string(dt));
  }
  return dt;
}

void check_rules(const EffectRules& rules) {
  const std::string where = "World rules for \"" + rules.effect + "\": ";
  if (!(std::isfinite(rules.radius) && rules.radius >= 0.0f)) {
    throw std::invalid_argument(where + "radius must be a finite number >= 0, got " + std::to_string(rules.radius));
  }
  if (!(rules.max_distance > 0.0f)) {
    throw std::invalid_argument(where + "max_distance must be > 0, got " + std::to_string(rules.max_distance));
  }
  if (rules.max_instances < 1 || rules.max_instances > kMaxInstances) {
    throw std::invalid_argument(where + "max_instances must be in [1, " + std::to_string(kMaxInstances) +
                                "], got " + std::to_string(rules.max_instances));
  }
}

WorldOptions checked(WorldOptions options) {
  check_threads(options);
  if (options.max_steps_per_advance < 1) {
    throw std::invalid_argument("World max_steps_per_advance must be at least 1, got " +
                                std::to_string(options.max_steps_per_advance));
  }
  if (options.culled_step_ratio < 2) {
    throw std::invalid_argument("World culled_step_ratio must be at least 2, got " +
                                std::to_string(options.culled_step_ratio));
  }
  if (options.max_events < 1) throw std::invalid_argument("World max_events must be at least 1");
  for (const EffectRules& rules : options.rules) check_rules(rules);
  return options;
}

bool finite(const Vec3f& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

// Builds its message only on failure: a trigger mid-game allocates nothing.
void check_trigger(std::string_view effect, Vec3f position, const TriggerOverrides& overrides) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("trigger \"" + std::string(effect) + "\": " + what);
  };
  if (!finite(position)) fail("the position must be finite");
  if (!finite(overrides.velocity)) fail("the velocity must be finite");
  if (overrides.duration && !(*overrides.duration > 0.0)) {
    fail("the duration must be > 0 s, got " + std::to_string(*overrides.duration));
  }
  if (!(std::isfinite(overrides.rate_scale) && overrides.rate_scale >= 0.0)) {
    fail("rate_scale must be a finite number >= 0, got " + std::to_string(overrides.rate_scale));
  }
}

}  // namespace

WorldImpl::WorldImpl(SceneData scene, WorldOptions options)
    : dt_(checked_dt(scene.dt)), fps_(scene.fps), integrator_(scene.integrator), camera_(scene.camera), light_(scene.light),
      seed_(scene.seed), forces_(std::move(scene.forces)), planes_(std::move(scene.planes)), colliders_(std::move(scene.colliders)),
      scene_effects_(std::move(scene.effects)), options_(checked(std::move(options))), guard_(scene.guard),
      collision_budget_(scene.collision_events) {
  if (options_.arena != nullptr) {
    arena_ = options_.arena;
  } else {
    // A prvalue: emplace takes its argument by reference, and task_arena::automatic is a
    // static member without a definition to refer to.
    const int concurrency = options_.threads == 0 ? int{tbb::task_arena::automatic} : options_.threads;
    own_arena_.emplace(concurrency);
    arena_ = &*own_arena_;
  }
  collider_turns_.assign(colliders_.size(), Eigen::Matrix3f::Identity());
  const SceneContext context{forces_, planes_, dt_, seed_, colliders_};
  effects_.reserve(scene_effects_.size());
  for (const EffectSpec& description : scene_effects_) {
    Slot slot{rules_for(description.name, description.type)};
    Effect effect = build_effect(description, context);
    if (slot.rules.max_particles != 0) effect.cap_particles(slot.rules.max_particles);
    effect.measure_phases(options_.measure_phases);
    effect.guard_steps(guard_.limits);
    effect.report_contacts(collision_budget_);
    for (const EffectLayer& layer : effect.layers()) {
      std::vector<std::uint32_t>& ends = slot.spring_ends.emplace_back();
      if (!layer.system) continue;
      for (const DampedSpring& spring : layer.system->model().springs.springs()) ends.insert(ends.end(), {spring.a, spring.b});
    }
    add_slot(std::move(effect), std::move(slot));
  }
  events_.reserve(options_.max_events);
  collisions_.reserve(collision_budget_ * static_cast<std::size_t>(options_.max_steps_per_advance));
  reserve_views();
  update_views();
}

void WorldImpl::add_slot(Effect effect, Slot slot) {
  add_planes(effect);
  effects_.push_back(std::move(effect));
  slots_.push_back(std::move(slot));
}

// A layer's planes are known before its pool is: the ground shows from the first frame.
void WorldImpl::add_planes(const Effect& effect) {
  for (const EffectLayer& layer : effect.layers()) {
    const ParticleModel& model = layer.system ? layer.system->model() : layer.blueprint.model;
    for (const Plane& plane : model.planes) {
      const PlaneView view{to_float3(plane.point), to_float3(plane.normal)};
      const bool known = std::any_of(planes_view_.begin(), planes_view_.end(), [&](const PlaneView& p) {
        return p.point == view.point && p.normal == view.normal;
      });
      if (!known) planes_view_.push_back(view);
    }
  }
}

EffectHandle WorldImpl::handle_of(std::size_t s) const noexcept {
  return slots_[s].in_use ? EffectHandle(static_cast<std::uint32_t>(s), slots_[s].generation) : EffectHandle{};
}

// A view per layer at most, so that update_views() never allocates.
void WorldImpl::reserve_views() {
  std::size_t layers = 0;
  for (const Effect& e : effects_) layers += e.layers().size();
  views_.reserve(layers);
}

// Events the host has seen (those of the last step() or advance()) go; those recorded since,
// by trigger() or stop(), stay for the host to read with this call's.
void WorldImpl::begin_events() noexcept {
  events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(events_seen_));
  collisions_.clear();
  collisions_dropped_ = 0;
}

EffectRules WorldImpl::rules_for(std::string_view name, std::string_view type) const {
  for (const EffectRules& rules : options_.rules) {
    if (rules.effect == name) return rules;
  }
  for (const EffectRules& rules : options_.rules) {
    if (rules.effect == type) return rules;
  }
  return default_rules(type);
}

WorldImpl::Template& WorldImpl::template_for(std::string_view effect) {
  for (Template& t : templates_) {
    if (t.name == effect) return t;
  }
  // A scene effect by name, else a preset by type.
  const auto scene_effect = std::find_if(scene_effects_.begin(), scene_effects_.end(),
                                         [&](const EffectSpec& d) { return d.name == effect; });
  if (scene_effect != scene_effects_.end()) return add_template(*scene_effect);
  try {
    return add_template(describe_effect_spec(effect, effect));
  } catch (const SceneError&) {
    std::string names;
    for (const EffectSpec& d : scene_effects_) names += "\"" + d.name + "\", ";
    for (const Template& t : templates_) names += "\"" + t.name + "\", ";
    throw std::invalid_argument("cannot trigger \"" + std::string(effect) + "\": no scene or prepared effect has that name (" +
                                names + "none else) and it is not a preset (" + triggerable_types() + ")");
  }
}

// The template's instances go after every slot so far.
WorldImpl::Template& WorldImpl::add_template(EffectSpec description) {
  const EffectRules rules = rules_for(description.name, description.type);
  const SceneContext context{forces_, planes_, dt_, seed_, colliders_};
  Template t{description.name, std::move(description), effects_.size(), rules.max_instances, 0};
  effects_.reserve(effects_.size() + t.slots);
  for (std::size_t i = 0; i < t.slots; ++i) {
    Effect instance = build_effect(t.description, context);
    if (rules.max_particles != 0) instance.cap_particles(rules.max_particles);
    instance.make_reusable();
    if (!instance.reusable()) {
      throw std::invalid_argument("cannot trigger \"" + t.name + "\": a " + t.description.type +
                                  " effect is a fixed set built with the scene, not an emitter");
    }
    instance.measure_phases(options_.measure_phases);
    instance.guard_steps(guard_.limits);
    instance.report_contacts(collision_budget_);
    add_slot(std::move(instance), Slot{rules, 0, false, false});
  }
  templates_.push_back(std::move(t));
  reserve_views();
  update_views();  // the effects moved
  return templates_.back();
}

void WorldImpl::prepare(EffectSpec description) {
  for (const Template& t : templates_) {
    if (t.name == description.name) {
      throw std::invalid_argument("World::prepare: an effect named \"" + t.name + "\" is prepared already");
    }
  }
  add_template(std::move(description));
}

void WorldImpl::prepare(std::string_view effect) { template_for(effect); }

EffectHandle WorldImpl::trigger(std::string_view effect, Vec3f position, const TriggerOverrides& overrides) {
  check_trigger(effect, position, overrides);
  Template& t = template_for(effect);
  // The instance free longest ago: slots are taken round from the one after the last.
  for (std::size_t k = 0; k < t.slots; ++k) {
    const std::size_t s = t.first_slot + (t.triggered + k) % t.slots;
    if (slots_[s].in_use) continue;
    const EffectPlacement& pattern = t.description.placement;
    EffectPlacement placement = pattern;
    placement.position = position;
    placement.velocity = to_vec3f(overrides.velocity);
    placement.start = time_;
    placement.end = time_ + overrides.duration.value_or(pattern.end - pattern.start);
    effects_[s].restart(placement, time_, trigger_seed(seed_, t.name, t.triggered),
                        static_cast<float>(overrides.rate_scale));
    ++t.triggered;
    Slot& slot = slots_[s];
    ++slot.generation;
    slot.in_use = true;
    slot.culled = view_ && !sphere_in_view(*view_, view_aspect_, position, slot.rules.radius, slot.rules.max_distance);
    return {static_cast<std::uint32_t>(s), slot.generation};
  }
  record({WorldEvent::Kind::trigger_refused, {}, time_, 1, to_float3(position)});
  return {};
}

std::optional<std::size_t> WorldImpl::slot_of(EffectHandle handle) const noexcept {
  const std::size_t s = handle.index();
  if (!handle || s >= slots_.size()) return std::nullopt;
  const Slot& slot = slots_[s];
  if (!slot.in_use || slot.generation != handle.generation()) return std::nullopt;
  return s;
}

EffectHandle WorldImpl::find(std::string_view name) const noexcept {
  for (std::size_t s = 0; s < scene_effects_.size(); ++s) {
    if (effects_[s].name() == name && slots_[s].in_use) return {static_cast<std::uint32_t>(s), slots_[s].generation};
  }
  return {};
}

bool WorldImpl::valid(EffectHandle handle) const noexcept { return slot_of(handle).has_value(); }

const Effect* WorldImpl::effect(EffectHandle handle) const noexcept {
  const auto s = slot_of(handle);
  return s ? &effects_[*s] : nullptr;
}

bool WorldImpl::culled(EffectHandle handle) const noexcept {
  const auto s = slot_of(handle);
  return s && slots_[*s].culled;
}

bool WorldImpl::stop(EffectHandle handle) noexcept {
  const auto s = slot_of(handle);
  if (!s) return false;
  effects_[*s].stop();
  if (effects_[*s].stage() == Effect::Stage::finished) {
    slots_[*s].in_use = false;
    record({WorldEvent::Kind::effect_finished, handle, time_, 0, to_float3(effects_[*s].emitter_position())});
    update_views();
  }
  return true;
}

bool WorldImpl::move(EffectHandle handle, Vec3f position, Vec3f velocity) {
  if (!finite(position) || !finite(velocity)) {
    throw std::invalid_argument("World::move needs a finite position and velocity");
  }
  const auto s = slot_of(handle);
  if (!s) return false;
  effects_[*s].move(position, velocity);
  return true;
}

ColliderHandle WorldImpl::find_collider(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    if (!name.empty() && colliders_[i].name == name) return ColliderHandle(static_cast<std::uint32_t>(i));
  }
  return {};
}

bool WorldImpl::move_collider(ColliderHandle handle, Vec3f centre, Rotation rotation, Vec3f velocity) {
  const Eigen::Quaternionf q(rotation.w, rotation.x, rotation.y, rotation.z);
  if (!finite(centre) || !finite(velocity) || !q.coeffs().allFinite() || q.norm() == 0.0f) {
    throw std::invalid_argument("World::move_collider needs a finite centre, velocity and non-zero rotation");
  }
  if (!handle || handle.index() >= colliders_.size()) return false;
  const std::size_t i = handle.index();
  // The host gives the orientation from the scene's; the sets take a turn from where it is.
  const Eigen::Matrix3f orientation = q.normalized().toRotationMatrix();
  const Eigen::Matrix3f turn = orientation * collider_turns_[i].transpose();
  collider_turns_[i] = orientation;
  Collider& scene_collider = colliders_[i];
  move_shape(scene_collider.shape, centre, turn);
  scene_collider.velocity = velocity;
  for (Effect& effect : effects_) effect.place_collider(i, centre, turn, velocity);
  return true;
}

void WorldImpl::set_view(const Camera& camera, float aspect) {
  if (!(std::isfinite(aspect) && aspect > 0.0f)) {
    throw std::invalid_argument("World::set_view needs a finite aspect > 0, got " + std::to_string(aspect));
  }
  view_ = camera;
  view_aspect_ = aspect;
  update_culling();
}

void WorldImpl::update_culling() noexcept {
  if (!view_) return;
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    Slot& slot = slots_[s];
    if (!slot.in_use) continue;
    slot.culled = !sphere_in_view(*view_, view_aspect_, effects_[s].emitter_position(), slot.rules.radius,
                                  slot.rules.max_distance);
  }
}

void WorldImpl::record(const WorldEvent& event) noexcept {
  if (events_.size() < events_.capacity()) {
    events_.push_back(event);
  } else {
    ++events_dropped_;
  }
}

void WorldImpl::step_effect(std::size_t s, std::uint64_t& allowance, StepLook look) {
  Effect& effect = effects_[s];
  Slot& slot = slots_[s];
  double h = dt_;
  // A waiting effect only counts time to its start, so culling it would only delay it.
  if (slot.culled && effect.stage() == Effect::Stage::running) {
    if (slot.rules.cull == CullPolicy::pause) return;
    if (slot.rules.cull == CullPolicy::lower_rate) {
      const auto ratio = static_cast<std::size_t>(options_.culled_step_ratio);
      if (steps_taken_ % ratio != 0) return;
      h *= static_cast<double>(ratio);
    }
  }
  const std::uint64_t overflowed = effect.overflowed();
  const std::uint64_t limited = effect.budget_limited();
  effect.step(integrator_, h, allowance, look);
  slot.look_deferred = look == StepLook::defer;
  collect_collisions(s);
  guard_effect(s, h);
  const EffectHandle handle(static_cast<std::uint32_t>(s), slot.generation);
  const double now = time_ + dt_;
  for (const EffectLayer& layer : effect.layers()) {
    if (!layer.blueprint.death_burst || !layer.system) continue;
    for (const ParticleDeath& death : layer.system->deaths()) {
      record({WorldEvent::Kind::burst, handle, now, layer.blueprint.death_burst->count, Float3{death.x, death.y, death.z}});
    }
  }
  if (effect.overflowed() != overflowed) {
    record({WorldEvent::Kind::pool_overflowed, handle, now, effect.overflowed() - overflowed,
            to_float3(effect.emitter_position())});
  }
  if (effect.budget_limited() != limited) {
    record({WorldEvent::Kind::budget_limited, handle, now, effect.budget_limited() - limited,
            to_float3(effect.emitter_position())});
  }
  if (effect.stage() == Effect::Stage::finished) {
    slot.in_use = false;
    record({WorldEvent::Kind::effect_finished, handle, now, 0, to_float3(effect.emitter_position())});
  }
}

// Each layer's impacts come in pool order; the scene's colliders are the first of every
// layer's set, so a shape index below their count names one; past the set come its planes.
void WorldImpl::collect_collisions(std::size_t s) noexcept {
  if (collision_budget_ == 0) return;
  const Effect& effect = effects_[s];
  const EffectHandle handle(static_cast<std::uint32_t>(s), slots_[s].generation);
  const double now = time_ + dt_;
  for (std::size_t l = 0; l < effect.layers().size(); ++l) {
    const ParticleSystem* system = effect.system(l);
    if (system == nullptr) continue;
    collisions_dropped_ += system->contacts_dropped();
    const auto shapes = static_cast<std::uint32_t>(system->model().colliders.colliders().size());
    for (const ContactEvent& c : system->contacts()) {
      if (step_collisions_ == collision_budget_) {
        ++collisions_dropped_;
        continue;
      }
      ++step_collisions_;
      const bool plane = c.collider >= shapes;
      const ColliderHandle scene_collider =
          !plane && c.collider < colliders_.size() ? ColliderHandle(c.collider) : ColliderHandle{};
      const std::uint32_t shape = plane ? c.collider - shapes : c.collider;
      collisions_.push_back({handle, scene_collider, static_cast<std::uint32_t>(l), shape, plane, now,
                             to_float3(c.position), to_float3(c.normal), c.speed, c.serial});
    }
  }
}

void WorldImpl::guard_effect(std::size_t s, double h) {
  Effect& effect = effects_[s];
  for (std::size_t layer = 0; layer < effect.layers().size(); ++layer) {
    ParticleSystem* system = effect.system(layer);
    if (system == nullptr) continue;
    // What the step itself checked (all it stepped, unless it saw a fault) is not read again.
    const std::optional<FaultyParticle> bad = first_fault(system->pool(), guard_.limits, system->guarded());
    if (!bad) continue;
    // A fault is rare: describing it may allocate.
    NumericalFault fault{EffectHandle(static_cast<std::uint32_t>(s), slots_[s].generation), effect.name(),
                         effect.type(), effect.layers()[layer].blueprint.name, steps_taken_ + 1, time_ + dt_,
                         ParticleFault{bad->index, bad->serial, to_float3(bad->position), to_float3(bad->velocity)}, 0,
                         guard_.on_fault, fault_cause(system->model(), system->pool(), integrator_, h)};
    if (guard_.on_fault == FaultAction::remove) {
      fault.removed = remove_faults(system->pool(), guard_.limits);
    } else {
      fault.removed = effect.alive();
      effect.halt();
    }
    record({WorldEvent::Kind::numerical_fault, fault.effect, fault.time, fault.removed, to_float3(bad->position)});
    faults_.push_back(std::move(fault));
    if (effect.stage() == Effect::Stage::finished) return;
  }
}

void WorldImpl::step_once(StepLook look) {
  const std::uint64_t budget = options_.particle_budget;
  const std::uint64_t live = alive();
  std::uint64_t allowance = budget == 0 ? std::numeric_limits<std::uint64_t>::max() : budget - std::min(budget, live);
  step_collisions_ = 0;
  arena_->execute([&] {
    for (std::size_t s = 0; s < effects_.size(); ++s) {
      if (slots_[s].in_use) step_effect(s, allowance, look);
    }
  });
  move_colliders();
  ++steps_taken_;
  // Accumulated like each system's own clock, so the two always agree.
  time_ += dt_;
}

// The scene's copy of the kinematic colliders moves as every running effect's does, step for
// step, so that effects that start later, instances triggered later and the views find them
// where the running effects' particles do; effects still waiting to start follow it.
void WorldImpl::move_colliders() {
  const float h = static_cast<float>(dt_);
  for (std::size_t i = 0; i < colliders_.size(); ++i) {
    Collider& c = colliders_[i];
    if (!c.moves()) continue;
    move_kinematically(c, h);
    collider_turns_[i] = turn_over(c.angular_velocity, h) * collider_turns_[i];
    for (std::size_t s = 0; s < effects_.size(); ++s) {
      if (slots_[s].in_use) effects_[s].follow_collider(i, c);
    }
  }
}

void WorldImpl::step() {
  begin_events();
  update_culling();
  step_once(StepLook::apply);
  update_views();
  events_seen_ = events_.size();
}

std::size_t WorldImpl::advance(double frame_dt) {
  if (!(std::isfinite(frame_dt) && frame_dt >= 0.0)) {
    throw std::invalid_argument("World::advance needs a non-negative frame time, got " + std::to_string(frame_dt));
  }
  begin_events();
  update_culling();
  const std::size_t steps =
      pay_steps(pending_, dropped_, frame_dt, dt_, static_cast<std::size_t>(options_.max_steps_per_advance));
  // Only the frame's end is drawn: the looks are given once, by the last step each effect takes.
  for (std::size_t i = 0; i < steps; ++i) step_once(i + 1 == steps ? StepLook::apply : StepLook::defer);
  finish_looks();
  update_views();
  events_seen_ = events_.size();
  return steps;
}

// Effects whose last step in the advance came before its last (a culled effect stepping at a
// lower rate, one that finished), given their look now.
void WorldImpl::finish_looks() {
  arena_->execute([&] {
    for (std::size_t s = 0; s < effects_.size(); ++s) {
      if (!std::exchange(slots_[s].look_deferred, false) || !slots_[s].in_use) continue;
      effects_[s].apply_look();
    }
  });
}

void WorldImpl::update_views() {
  collider_views_.update(colliders_);
  views_.clear();
  for (std::size_t s = 0; s < effects_.size(); ++s) {
    if (!slots_[s].in_use) continue;
    const Effect& effect = effects_[s];
    for (std::size_t l = 0; l < effect.layers().size(); ++l) {
      const EffectLayer& layer = effect.layers()[l];
      if (!layer.system || layer.system->pool().alive() == 0) continue;
      ParticleView view = pool_view(layer.system->pool(), effect.blend());
      view.effect = handle_of(s);
      show_layer_look(effect.name(), layer.blueprint, view);
      if (l < slots_[s].spring_ends.size()) view.springs = slots_[s].spring_ends[l];
      views_.push_back(view);
    }
  }
}

std::size_t WorldImpl::alive() const noexcept {
  std::size_t n = 0;
  for (const Effect& effect : effects_) n += effect.alive();
  return n;
}

std::size_t WorldImpl::bytes() const noexcept {
  std::size_t n = 0;
  for (const Effect& effect : effects_) n += effect.bytes();
  return n;
}

std::string WorldImpl::state_hash() const {
  StateHash hash;
  for (const Effect& effect : effects_) {
    for (const EffectLayer& layer : effect.layers()) {
      if (layer.system) hash_pool(layer.system->pool(), hash);
    }
  }
  return hash.hex();
}

EffectStats WorldImpl::slot_stats(std::size_t s) const {
  const Effect& effect = effects_.at(s);
  EffectStats stats;
  stats.handle = handle_of(s);
  stats.name = effect.name();
  stats.type = effect.type();
  switch (effect.stage()) {
    case Effect::Stage::waiting: stats.stage = EffectStage::waiting; break;
    case Effect::Stage::running: stats.stage = EffectStage::running; break;
    case Effect::Stage::finished: stats.stage = EffectStage::finished; break;
  }
  stats.time = effect.time();
  stats.emitter = to_float3(effect.emitter_position());
  stats.layers = effect.layers().size();
  stats.alive = effect.alive();
  stats.peak_alive = effect.peak_alive();
  for (const EffectLayer& layer : effect.layers()) {
    if (layer.system) stats.capacity += layer.system->pool().capacity();
  }
  stats.bytes = effect.bytes();
  stats.spawned = effect.spawned();
  stats.overflowed = effect.overflowed();
  stats.budget_limited = effect.budget_limited();
  stats.particle_steps = effect.particle_steps();
  const StepTimings t = effect.timings();
  stats.timings = {effect.emit_seconds(), t.forces, t.integrate, t.collide, t.age, t.compact};
  return stats;
}

std::optional<EffectStats> WorldImpl::stats(EffectHandle handle) const noexcept {
  const auto s = slot_of(handle);
  if (!s) return std::nullopt;
  return slot_stats(*s);
}

std::optional<EffectEnergy> WorldImpl::energy(EffectHandle handle) const {
  const auto s = slot_of(handle);
  if (!s) return std::nullopt;
  EffectEnergy energy;
  bool any = false;
  for (const EffectLayer& layer : effects_[*s].layers()) {
    if (!layer.system) continue;
    const ParticleSystem& system = *layer.system;
    any = true;
    energy.has_springs = energy.has_springs || !system.model().springs.empty();
    const double stretch = max_spring_stretch(system);
    if (!(stretch <= energy.max_spring_stretch)) energy.max_spring_stretch = stretch;  // NaN is kept, so it shows
    const EnergyBreakdown e = mechanical_energy(system);
    energy.kinetic += e.kinetic;
    energy.gravity += e.gravity;
    energy.springs += e.springs;
    energy.finite = energy.finite && state_is_finite(system.pool());
  }
  if (!any) return std::nullopt;
  return energy;
}

}  // namespace plume
