#pragma once
// Effect: one entry of a scene at run time, its layers' pools and how it steps them.
//
// A preset effect (smoke, fire, snow, fireworks) holds nothing until the step in which its
// start falls: then each layer's pool is allocated at the capacity its blueprint chose,
// once. Each step then runs, in a fixed order: every layer's particle step (integrate,
// collide, age, compact; deaths recorded where a layer bursts them, impacts where it reacts
// to them), the death and impact bursts in layer order, and the emitters for the part of
// the step inside [start, end). After end,
// once every layer is empty, the pools are released and the effect costs nothing more.
//
// A "particles", "cloth" or "jello" effect is a fixed set built with the scene and stepped
// until the end.
//
// Each effect keeps its own clock, so an effect the World pauses (off-screen, by its cull
// policy) resumes exactly where it stopped. An effect made reusable keeps its pools when it
// finishes and can be restarted, as a triggered instance is, without allocating.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <plume/blend_mode.hpp>

#include "core/integrator.hpp"
#include "effects/presets/layer_blueprint.hpp"
#include "effects/scene/effect_placement.hpp"
#include "systems/particle_system.hpp"
#include "systems/step_timings.hpp"

namespace plume {

// One layer at run time: its blueprint, its emitter's clock, and its system while allocated.
struct EffectLayer {
  LayerBlueprint blueprint;
  std::uint64_t seed = 0;  // the layer's random stream
  std::optional<EmissionSchedule> schedule;
  std::optional<ParticleSystem> system;
};

class Effect {
 public:
  enum class Stage { waiting, running, finished };

  // A preset effect; nothing is allocated until its start. `seed` keys its random numbers.
  Effect(std::string name, std::string type, BlendMode blend, EffectPlacement placement,
         std::vector<LayerBlueprint> layers, std::uint64_t seed);
  // A fixed set of particles ("particles", "cloth", "jello"), already spawned where
  // `placement` put it: running from the start, never finishing.
  Effect(std::string name, std::string type, EffectPlacement placement, ParticleSystem system);

  // Steps the effect over its time [time(), time() + dt). New particles take at most
  // `allowance` (the budget left); it is reduced by those spawned, and the shortfall is
  // counted in budget_limited(). `look` as for ParticleSystem::step.
  void step(Integrator method, double dt, std::uint64_t& allowance, StepLook look = StepLook::apply);
  // Gives every layer's particles the look for their age: after steps that deferred it.
  void apply_look();
  // Steps with no budget.
  void step(Integrator method, double dt);

  // Allocates every layer's pool now and keeps them from then on: finished, the effect
  // waits (Stage::finished) to be restarted.
  void make_reusable();
  // Runs a reusable, finished effect again from time t at `placement`, with the random
  // stream `seed` and the emitters' rates times `rate_scale`. Allocates nothing.
  void restart(const EffectPlacement& placement, double t, std::uint64_t seed, float rate_scale);
  // Stops emitting now; the particles alive live out their lifetimes. A fixed set
  // ("particles", "cloth", "jello") finishes at once.
  void stop();
  // Ends the effect at once: every particle goes, the effect finishes.
  void halt();
  // Puts the emitter at `position`, moving on at `velocity` from now on.
  void move(Vec3f position, Vec3f velocity);
  // Places collider i of every layer's set (the scene's colliders come first in each; a layer
  // with fewer has none of the scene's), in its running system and in its blueprint, which
  // a pool allocated later starts from (ColliderSet::place).
  void place_collider(std::size_t i, const Vec3f& centre, const Eigen::Matrix3f& turn, const Vec3f& velocity);
  // Puts scene collider i of the layers that do not step now (waiting or finished, or their
  // blueprints) where `now` is: a kinematic collider's scene copy after a step, which the
  // running layers' copies keep up with by themselves.
  void follow_collider(std::size_t i, const Collider& now);
  // Shrinks the layers' pools so that together they hold at most `most` particles (before
  // they are allocated; a fixed set is left as built).
  void cap_particles(std::size_t most);
  // Measure per-phase timings of every layer (from now on, and for pools allocated later).
  void measure_phases(bool on);
  // Every layer's step checks its particles against `limits` (ParticleSystem::set_guard),
  // from now on and for pools allocated later.
  void guard_steps(const GuardLimits& limits);
  // Keep at least `budget` impacts a step in every layer that collides (from now on, and for
  // pools allocated later), for the host's collision events; a layer's "on_collision" may
  // keep more. Call before the first step.
  void report_contacts(std::size_t budget);

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& type() const noexcept { return type_; }
  [[nodiscard]] BlendMode blend() const noexcept { return blend_; }
  [[nodiscard]] const EffectPlacement& placement() const noexcept { return placement_; }
  [[nodiscard]] Stage stage() const noexcept { return stage_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] bool reusable() const noexcept { return reusable_; }
  // Where the emitter is now.
  [[nodiscard]] Vec3f emitter_position() const noexcept { return emitter_position_at(time_); }
  [[nodiscard]] std::span<const EffectLayer> layers() const noexcept { return layers_; }
  // Layer i's system, or null while it holds no pool.
  [[nodiscard]] const ParticleSystem* system(std::size_t layer = 0) const noexcept {
    return layers_[layer].system ? &*layers_[layer].system : nullptr;
  }
  [[nodiscard]] ParticleSystem* system(std::size_t layer = 0) noexcept {
    return layers_[layer].system ? &*layers_[layer].system : nullptr;
  }

  [[nodiscard]] std::size_t alive() const noexcept;      // live particles over all layers
  [[nodiscard]] std::size_t peak_alive() const noexcept { return peak_alive_; }  // most after any step
  [[nodiscard]] std::size_t bytes() const noexcept;      // bytes the allocated pools hold
  [[nodiscard]] std::uint64_t spawned() const noexcept { return spawned_; }
  // Spawns dropped because a pool was full (the overflow policy: new particles are dropped,
  // the living are never displaced), over the effect's whole run.
  [[nodiscard]] std::uint64_t overflowed() const noexcept;
  [[nodiscard]] std::uint64_t particle_steps() const noexcept;  // particles stepped, all layers
  [[nodiscard]] StepTimings timings() const noexcept;            // the layers' phases, summed
  [[nodiscard]] double emit_seconds() const noexcept { return emit_seconds_; }
  // Spawns left out because the World's particle budget was spent, over the whole run.
  [[nodiscard]] std::uint64_t budget_limited() const noexcept { return budget_limited_; }

 private:
  friend struct CheckpointAccess;  // effects/checkpoint: saves and restores the whole state

  void allocate();
  void keep_contacts(EffectLayer& layer) const;
  void emit(double dt, std::uint64_t& allowance);
  void release();
  [[nodiscard]] Vec3f emitter_position_at(double t) const noexcept;
  [[nodiscard]] std::uint64_t take(std::uint64_t due, std::uint64_t& allowance) noexcept;

  std::string name_;
  std::string type_;
  BlendMode blend_ = BlendMode::alpha;
  EffectPlacement placement_;
  std::vector<EffectLayer> layers_;
  Stage stage_ = Stage::waiting;
  double time_ = 0.0;
  // The emitter moves from placement_.position at placement_.velocity from anchor_time_.
  double anchor_time_ = 0.0;
  bool fixed_set_ = false;  // "particles", "cloth", "jello": no emitters, never reused
  bool reusable_ = false;
  bool measuring_ = false;
  std::optional<GuardLimits> guard_;
  std::size_t reported_contacts_ = 0;  // report_contacts' budget
  std::uint64_t budget_limited_ = 0;
  std::uint64_t spawned_ = 0;
  std::size_t peak_alive_ = 0;
  // What released pools had counted, so totals survive the release.
  std::uint64_t released_overflow_ = 0;
  std::uint64_t released_particle_steps_ = 0;
  StepTimings released_timings_;
  double emit_seconds_ = 0.0;
};

}  // namespace plume
