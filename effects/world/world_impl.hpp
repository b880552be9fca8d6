#pragma once
// WorldImpl: what the public World (include/plume/world.hpp, which says what a World does)
// holds behind its pointer: the slots of effects, their rules and generations, the
// templates of triggered effects, the events, faults and views of the last step.
#include <tbb/task_arena.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <plume/collider_handle.hpp>
#include <plume/collider_view.hpp>
#include <plume/collision_event.hpp>
#include <plume/effect_handle.hpp>
#include <plume/effect_rules.hpp>
#include <plume/effect_stats.hpp>
#include <plume/numerical_fault.hpp>
#include <plume/particle_view.hpp>
#include <plume/plane_view.hpp>
#include <plume/rotation.hpp>
#include <plume/trigger_overrides.hpp>
#include <plume/world_event.hpp>
#include <plume/world_options.hpp>

#include "core/forces/force_field.hpp"
#include "core/integrator.hpp"
#include "core/plane_collider.hpp"
#include "effects/scene/scene_data.hpp"
#include "effects/world/collider_mesh.hpp"
#include "effects/world/effect.hpp"
#include "effects/world/fault_policy.hpp"

namespace plume {

class WorldImpl {
 public:
  // Builds the effects the scene lists, in its order. Throws std::invalid_argument for bad
  // options (threads outside [0, kMaxThreads], both threads and an arena, a step cap below 1,
  // rules out of range) or a dt that is not a positive finite number.
  WorldImpl(SceneData scene, WorldOptions options);
  WorldImpl(const WorldImpl&) = delete;
  WorldImpl& operator=(const WorldImpl&) = delete;

  // One fixed step of the scene's dt, with the scene's integrator, for every effect; the
  // events are this step's.
  void step();
  // Advances by frame_dt seconds of the host's time in fixed steps of dt: the time owed is
  // carried from call to call, so over many frames the world keeps pace exactly. At most
  // max_steps_per_advance steps run per call; time owed beyond them is dropped and counted
  // in dropped_time(). Returns the steps taken; the events are those of all of them.
  std::size_t advance(double frame_dt);

  // Starts an instance of `effect` (a scene effect's name, else a preset type) with its
  // emitter at `position`, from now. Returns its handle, or a null handle (and a
  // trigger_refused event) when all of the effect's max_instances are busy. The first
  // trigger of an effect builds its instances unless prepare() did. Throws
  // std::invalid_argument for an unknown effect or a non-finite position or override.
  EffectHandle trigger(std::string_view effect, Vec3f position, const TriggerOverrides& overrides = {});
  // Builds the instances of `effect` now, pools and all, so that triggering it never
  // allocates. Throws like trigger().
  void prepare(std::string_view effect);
  // Makes `description` an effect to trigger by its name, instances built now: a preset
  // with parameters of the host's own (describe_effect, then change what differs). Throws
  // std::invalid_argument when an effect of that name is prepared already.
  void prepare(EffectSpec description);
  // The scene effect of this name, or a null handle.
  [[nodiscard]] EffectHandle find(std::string_view name) const noexcept;
  // Whether the handle names an effect that has not finished.
  [[nodiscard]] bool valid(EffectHandle handle) const noexcept;
  // The effect, or null for a stale or null handle.
  [[nodiscard]] const Effect* effect(EffectHandle handle) const noexcept;
  [[nodiscard]] std::optional<EffectStats> stats(EffectHandle handle) const noexcept;
  [[nodiscard]] EffectStats slot_stats(std::size_t slot) const;
  [[nodiscard]] std::optional<EffectEnergy> energy(EffectHandle handle) const;
  [[nodiscard]] std::span<const PlaneView> planes() const noexcept { return planes_view_; }
  [[nodiscard]] std::span<const ColliderView> collider_views() const noexcept { return collider_views_.views(); }
  // The scene's colliders where the last step left them (the World's own copy).
  [[nodiscard]] std::span<const Collider> scene_colliders() const noexcept { return colliders_; }
  // Stops the effect emitting; its particles live out their lives. False for a stale handle.
  bool stop(EffectHandle handle) noexcept;
  // Moves the effect's emitter to `position`, moving on at `velocity`. False for a stale
  // handle; throws std::invalid_argument for a non-finite position or velocity.
  bool move(EffectHandle handle, Vec3f position, Vec3f velocity = Vec3f::Zero());
  // Whether the effect is culled now (off-screen or far, by the last view set).
  [[nodiscard]] bool culled(EffectHandle handle) const noexcept;
  // The scene collider of this name, or a null handle.
  [[nodiscard]] ColliderHandle find_collider(std::string_view name) const noexcept;
  // Moves the scene collider in every effect, and in the scene's list for effects built
  // later (World::move_collider).
  bool move_collider(ColliderHandle handle, Vec3f centre, Rotation rotation, Vec3f velocity);

  // Sets the camera culling tests against (aspect: width / height). Until one is set,
  // nothing is culled.
  void set_view(const Camera& camera, float aspect);

  // The events of the last step() or advance(), after those of the trigger() and stop()
  // calls made before it.
  [[nodiscard]] std::span<const WorldEvent> events() const noexcept { return events_; }
  [[nodiscard]] std::uint64_t events_dropped() const noexcept { return events_dropped_; }
  [[nodiscard]] std::span<const CollisionEvent> collisions() const noexcept { return collisions_; }
  [[nodiscard]] std::uint64_t collisions_dropped() const noexcept { return collisions_dropped_; }
  // Every fault the numerical guard found, oldest first (the scene's "guard" says whether
  // the effect was stopped or the bad particles removed).
  [[nodiscard]] std::span<const NumericalFault> faults() const noexcept { return faults_; }
  // Every layer with live particles, after the last step; valid until the next step,
  // advance, trigger, prepare or stop.
  [[nodiscard]] std::span<const ParticleView> particles() const noexcept { return views_; }
  // How far the host's time is past the last step, in steps: in [0, 1). A renderer draws
  // x + interpolation() dt v to show the particles at the host's time.
  [[nodiscard]] double interpolation() const noexcept { return pending_ / dt_; }
  // Live particles over every effect.
  [[nodiscard]] std::size_t alive() const noexcept;

  [[nodiscard]] std::size_t steps_taken() const noexcept { return steps_taken_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] double fps() const noexcept { return fps_; }
  [[nodiscard]] Integrator integrator() const noexcept { return integrator_; }
  [[nodiscard]] const Camera& camera() const noexcept { return camera_; }
  [[nodiscard]] const Light& light() const noexcept { return light_; }
  // Every slot's effect, in slot order; idle instance slots hold no particles.
  [[nodiscard]] std::span<const Effect> effects() const noexcept { return effects_; }
  [[nodiscard]] tbb::task_arena& arena() const noexcept { return *arena_; }
  // Time owed by advance() that is not yet stepped (less than dt), and time dropped.
  [[nodiscard]] double pending_time() const noexcept { return pending_; }
  [[nodiscard]] double dropped_time() const noexcept { return dropped_; }
  // Bytes held by every allocated pool.
  [[nodiscard]] std::size_t bytes() const noexcept;

  // Sixteen hex digits over every live particle of every effect, in slot order and then
  // layer order (hash_pool).
  [[nodiscard]] std::string state_hash() const;

 private:
  friend struct CheckpointAccess;  // effects/checkpoint: saves and restores the whole state

  // What the World keeps beside each slot's Effect.
  struct Slot {
    EffectRules rules;
    std::uint32_t generation = 1;
    bool in_use = true;
    bool culled = false;
    bool look_deferred = false;  // its last step in this advance deferred the look
    // Per layer, its springs' ends as index pairs for ParticleView::springs (fixed sets only:
    // their particles never move between slots).
    std::vector<std::vector<std::uint32_t>> spring_ends{};
  };
  // An effect that is triggered: where its instances' slots are.
  struct Template {
    std::string name;
    EffectSpec description;
    std::size_t first_slot = 0;
    std::size_t slots = 0;
    std::uint64_t triggered = 0;
  };

  // One step of every effect; all but an advance's last defer the look (StepLook), and
  // finish_looks() gives it to the effects whose last step deferred it.
  void step_once(StepLook look);
  void step_effect(std::size_t slot, std::uint64_t& allowance, StepLook look);
  void finish_looks();
  void guard_effect(std::size_t slot, double h);
  void record(const WorldEvent& event) noexcept;
  void collect_collisions(std::size_t slot) noexcept;
  void update_culling() noexcept;
  void update_views();
  void move_colliders();
  void reserve_views();
  void add_planes(const Effect& effect);
  void add_slot(Effect effect, Slot slot);
  [[nodiscard]] EffectHandle handle_of(std::size_t slot) const noexcept;
  void begin_events() noexcept;
  [[nodiscard]] EffectRules rules_for(std::string_view name, std::string_view type) const;
  [[nodiscard]] std::optional<std::size_t> slot_of(EffectHandle handle) const noexcept;
  Template& template_for(std::string_view effect);
  Template& add_template(EffectSpec description);

  double dt_;
  double fps_;
  Integrator integrator_;
  Camera camera_;
  Light light_;
  std::uint64_t seed_;
  std::vector<ForceField> forces_;
  std::vector<Plane> planes_;
  std::vector<Collider> colliders_;
  // Each scene collider's orientation relative to the scene's, as the host last set it.
  std::vector<Eigen::Matrix3f> collider_turns_;
  std::vector<EffectSpec> scene_effects_;
  WorldOptions options_;
  std::optional<tbb::task_arena> own_arena_;
  tbb::task_arena* arena_;
  std::vector<Effect> effects_;
  std::vector<Slot> slots_;
  std::vector<Template> templates_;
  FaultPolicy guard_;
  std::vector<NumericalFault> faults_;
  std::vector<WorldEvent> events_;
  std::size_t events_seen_ = 0;  // events_[0, events_seen_) were handed out by the last step
  std::uint64_t events_dropped_ = 0;
  // Impacts of the last step() or advance(): at most collision_budget_ a step, in slot order.
  std::size_t collision_budget_ = 0;
  std::vector<CollisionEvent> collisions_;
  std::size_t step_collisions_ = 0;  // kept in the step being taken
  std::uint64_t collisions_dropped_ = 0;
  std::vector<ParticleView> views_;
  std::vector<PlaneView> planes_view_;
  ColliderViews collider_views_;  // the scene colliders' surfaces, for drawing
  std::optional<Camera> view_;
  float view_aspect_ = 1.0f;
  std::size_t steps_taken_ = 0;
  double time_ = 0.0;
  double pending_ = 0.0;
  double dropped_ = 0.0;
};

}  // namespace plume
