// The public World (include/plume/world.hpp): every call passes to the WorldImpl behind it,
// converting the public Float3 and description types on the way.
#include <plume/world.hpp>

#include <tbb/task_arena.h>

#include "effects/scene/float3_conversion.hpp"
#include "effects/scene/scene_access.hpp"
#include "effects/world/world_impl.hpp"

namespace plume {

World::World(Scene scene, WorldOptions options)
    : impl_(std::make_unique<WorldImpl>(std::move(SceneAccess::data(scene)), std::move(options))) {}
World::World(World&& other) noexcept = default;
World& World::operator=(World&& other) noexcept = default;
World::~World() = default;

void World::step() { impl_->step(); }
std::size_t World::advance(double frame_dt) { return impl_->advance(frame_dt); }

EffectHandle World::trigger(std::string_view effect, Float3 position, const TriggerOverrides& overrides) {
  return impl_->trigger(effect, to_vec3f(position), overrides);
}
void World::prepare(std::string_view effect) { impl_->prepare(effect); }
void World::prepare(const EffectDescription& description) { impl_->prepare(SceneAccess::spec(description)); }
EffectHandle World::find(std::string_view name) const noexcept { return impl_->find(name); }
bool World::valid(EffectHandle handle) const noexcept { return impl_->valid(handle); }
bool World::stop(EffectHandle handle) noexcept { return impl_->stop(handle); }
bool World::move(EffectHandle handle, Float3 position, Float3 velocity) {
  return impl_->move(handle, to_vec3f(position), to_vec3f(velocity));
}
bool World::culled(EffectHandle handle) const noexcept { return impl_->culled(handle); }
ColliderHandle World::find_collider(std::string_view name) const noexcept { return impl_->find_collider(name); }
bool World::move_collider(ColliderHandle handle, Float3 centre, Rotation rotation, Float3 velocity) {
  return impl_->move_collider(handle, to_vec3f(centre), rotation, to_vec3f(velocity));
}

std::optional<EffectStats> World::stats(EffectHandle handle) const noexcept { return impl_->stats(handle); }
std::size_t World::slot_count() const noexcept { return impl_->effects().size(); }
EffectStats World::slot_stats(std::size_t slot) const { return impl_->slot_stats(slot); }
std::optional<EffectEnergy> World::energy(EffectHandle handle) const { return impl_->energy(handle); }

void World::set_view(const Camera& camera, float aspect) { impl_->set_view(camera, aspect); }

std::span<const WorldEvent> World::events() const noexcept { return impl_->events(); }
std::uint64_t World::events_dropped() const noexcept { return impl_->events_dropped(); }
std::span<const CollisionEvent> World::collisions() const noexcept { return impl_->collisions(); }
std::uint64_t World::collisions_dropped() const noexcept { return impl_->collisions_dropped(); }
std::span<const NumericalFault> World::faults() const noexcept { return impl_->faults(); }
std::span<const ParticleView> World::particles() const noexcept { return impl_->particles(); }
std::span<const PlaneView> World::planes() const noexcept { return impl_->planes(); }
std::span<const ColliderView> World::colliders() const noexcept { return impl_->collider_views(); }
double World::interpolation() const noexcept { return impl_->interpolation(); }
std::size_t World::alive() const noexcept { return impl_->alive(); }

std::size_t World::steps_taken() const noexcept { return impl_->steps_taken(); }
double World::time() const noexcept { return impl_->time(); }
double World::dt() const noexcept { return impl_->dt(); }
double World::fps() const noexcept { return impl_->fps(); }
std::string_view World::integrator() const noexcept { return name(impl_->integrator()); }
const Camera& World::camera() const noexcept { return impl_->camera(); }
const Light& World::light() const noexcept { return impl_->light(); }
tbb::task_arena& World::arena() const noexcept { return impl_->arena(); }
int World::threads() const noexcept { return impl_->arena().max_concurrency(); }
double World::pending_time() const noexcept { return impl_->pending_time(); }
double World::dropped_time() const noexcept { return impl_->dropped_time(); }
std::size_t World::bytes() const noexcept { return impl_->bytes(); }
std::string World::state_hash() const { return impl_->state_hash(); }

}  // namespace plume
