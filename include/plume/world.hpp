#pragma once
// World: a scene's effects, built and stepped together on the host's threads, with the
// controls a game loop needs. The one header a game includes (<plume/plume.hpp> is the same).
//
//   plume::World world(plume::load_scene("campfire.json"), {.threads = 2});
//   world.prepare("fireworks");                      // build its instances now, not mid-game
//   while (running) {
//     world.set_view(camera, 16.0f / 9.0f);          // culling follows the player's camera
//     if (launch) shells = world.trigger("fireworks", {0, 0, 0}, {.duration = 3.0});
//     world.move(torch, torch_position, torch_velocity);
//     world.advance(frame_dt);   // fixed steps of the scene's dt, leftover time carried over
//     for (const plume::WorldEvent& e : world.events()) play_sound(e);
//     draw(world.particles(), world.interpolation());  // valid until the next advance
//   }
//
// The World runs every step inside one tbb::task_arena, its own of the requested size or the
// host's; it calls no host code, so nothing of the host's runs on worker threads. Results do
// not depend on the thread count: each effect's step is bit-identical at any count, and
// everything between effects (budget, events, triggers) runs serially in slot order.
//
// Effects live in slots: the scene's effects first, in scene order, then the instances of
// each effect that is triggered (a preset by type, or a scene effect by name as a template),
// built the first time it is triggered or prepared and reused from then on, so that after
// warm-up triggering, stepping, bursting and dying allocate nothing. A handle names a slot
// and its generation; handles to finished effects are rejected.
//
// After each effect's step a numerical guard scans its particles for a state that is not
// finite or has run away; the scene's "guard" stops the effect or removes them, and the
// fault is kept in faults() with its likely cause.
//
// Only effects that matter are simulated: with a view set, an effect whose sphere (its
// rules' radius about the emitter) is off-screen or too far is paused or stepped at a lower
// rate, as its CullPolicy says; a particle budget caps what all effects spawn together.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <plume/camera.hpp>
#include <plume/light.hpp>
#include <plume/collider_handle.hpp>
#include <plume/collider_view.hpp>
#include <plume/collision_event.hpp>
#include <plume/effect_handle.hpp>
#include <plume/effect_rules.hpp>
#include <plume/effect_stats.hpp>
#include <plume/float3.hpp>
#include <plume/numerical_fault.hpp>
#include <plume/particle_view.hpp>
#include <plume/plane_view.hpp>
#include <plume/rotation.hpp>
#include <plume/scene.hpp>
#include <plume/trigger_overrides.hpp>
#include <plume/world_event.hpp>
#include <plume/world_options.hpp>

namespace plume {

class WorldImpl;
struct WorldAccess;

class World {
 public:
  // Builds the effects the scene lists, in its order. Throws std::invalid_argument for bad
  // options (threads outside [0, kMaxThreads], both threads and an arena, a step cap below 1,
  // rules out of range) or a dt that is not a positive finite number.
  explicit World(Scene scene, WorldOptions options = {});
  World(World&& other) noexcept;
  World& operator=(World&& other) noexcept;
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  ~World();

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
  EffectHandle trigger(std::string_view effect, Float3 position, const TriggerOverrides& overrides = {});
  // Builds the instances of `effect` now, pools and all, so that triggering it never
  // allocates. Throws like trigger().
  void prepare(std::string_view effect);
  // Makes `description` an effect to trigger by its name, instances built now: a preset
  // with parameters of the host's own (describe_effect, then set what differs). Throws
  // std::invalid_argument when an effect of that name is prepared already.
  void prepare(const EffectDescription& description);
  // The scene effect of this name, or a null handle.
  [[nodiscard]] EffectHandle find(std::string_view name) const noexcept;
  // Whether the handle names an effect that has not finished.
  [[nodiscard]] bool valid(EffectHandle handle) const noexcept;
  // Stops the effect emitting; its particles live out their lives. False for a stale handle.
  bool stop(EffectHandle handle) noexcept;
  // Moves the effect's emitter to `position`, moving on at `velocity`. False for a stale
  // handle; throws std::invalid_argument for a non-finite position or velocity.
  bool move(EffectHandle handle, Float3 position, Float3 velocity = {});
  // Whether the effect is culled now (off-screen or far, by the last view set).
  [[nodiscard]] bool culled(EffectHandle handle) const noexcept;

  // The scene collider of this "name" (the scene's top-level "colliders"), or a null handle.
  [[nodiscard]] ColliderHandle find_collider(std::string_view name) const noexcept;
  // Puts the collider where a game object is: its centre (the point it turns about: a
  // sphere's or box's centre, a capsule's middle, a height field's or level set's box middle)
  // at `centre`, turned by `rotation` from how the scene placed it, moving on at `velocity`
  // (its surface velocity in the response). Every effect's copy moves, those not started yet
  // included; the jump counts as the next step's motion, so no particle is passed. False for
  // a null or unknown handle; throws std::invalid_argument for a non-finite value or a zero
  // rotation.
  bool move_collider(ColliderHandle handle, Float3 centre, Rotation rotation = {}, Float3 velocity = {});

  // What the effect is doing and has done, or nothing for a stale or null handle.
  [[nodiscard]] std::optional<EffectStats> stats(EffectHandle handle) const noexcept;
  // Every slot, in slot order: the scene's effects, then every built instance (an idle
  // one's stats carry a null handle and its totals so far).
  [[nodiscard]] std::size_t slot_count() const noexcept;
  [[nodiscard]] EffectStats slot_stats(std::size_t slot) const;
  // The effect's mechanical energy and springs' stretch, computed now over its particles;
  // nothing for a stale handle or an effect that holds no particles yet.
  [[nodiscard]] std::optional<EffectEnergy> energy(EffectHandle handle) const;

  // Sets the camera culling tests against (aspect: width / height). Until one is set,
  // nothing is culled.
  void set_view(const Camera& camera, float aspect);

  // The events of the last step() or advance(), after those of the trigger() and stop()
  // calls made before it.
  [[nodiscard]] std::span<const WorldEvent> events() const noexcept;
  [[nodiscard]] std::uint64_t events_dropped() const noexcept;
  // The impacts on colliders of the last step() or advance() (every step of it, each up to
  // the scene's "collision_events" budget), and those past the budget. Empty, and none
  // dropped, for a scene without a budget.
  [[nodiscard]] std::span<const CollisionEvent> collisions() const noexcept;
  [[nodiscard]] std::uint64_t collisions_dropped() const noexcept;
  // Every fault the numerical guard found, oldest first (the scene's "guard" says whether
  // the effect was stopped or the bad particles removed).
  [[nodiscard]] std::span<const NumericalFault> faults() const noexcept;
  // Every layer with live particles, after the last step; valid until the next step,
  // advance, trigger, prepare or stop.
  [[nodiscard]] std::span<const ParticleView> particles() const noexcept;
  // Every distinct plane the effects collide with, for drawing the ground (known before
  // the effects' pools are, so the ground shows from the first frame).
  [[nodiscard]] std::span<const PlaneView> planes() const noexcept;
  // Every scene collider's surface as triangles where the last step left it, in the scene's
  // order (<plume/collider_view.hpp>); valid until the next step or advance.
  [[nodiscard]] std::span<const ColliderView> colliders() const noexcept;
  // How far the host's time is past the last step, in steps: in [0, 1). A renderer draws
  // x + interpolation() dt v to show the particles at the host's time.
  [[nodiscard]] double interpolation() const noexcept;
  // Live particles over every effect.
  [[nodiscard]] std::size_t alive() const noexcept;

  [[nodiscard]] std::size_t steps_taken() const noexcept;
  [[nodiscard]] double time() const noexcept;
  [[nodiscard]] double dt() const noexcept;
  [[nodiscard]] double fps() const noexcept;
  [[nodiscard]] std::string_view integrator() const noexcept;  // "symplectic_euler", ...
  [[nodiscard]] const Camera& camera() const noexcept;         // the scene's
  [[nodiscard]] const Light& light() const noexcept;           // the scene's
  [[nodiscard]] tbb::task_arena& arena() const noexcept;
  [[nodiscard]] int threads() const noexcept;  // the arena's concurrency
  // Time owed by advance() that is not yet stepped (less than dt), and time dropped.
  [[nodiscard]] double pending_time() const noexcept;
  [[nodiscard]] double dropped_time() const noexcept;
  // Bytes held by every allocated pool.
  [[nodiscard]] std::size_t bytes() const noexcept;

  // Sixteen hex digits over every live particle of every effect, in slot order and then
  // layer order: equal hashes, equal states.
  [[nodiscard]] std::string state_hash() const;

 private:
  friend struct WorldAccess;  // Plume's own tests and tools, past the public API
  std::unique_ptr<WorldImpl> impl_;
};

}  // namespace plume
