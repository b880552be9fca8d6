// The World's state in a checkpoint (checkpoint_access.hpp says what is kept).
#include <string>

#include "effects/checkpoint/checkpoint_access.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/collider_poses.hpp"
#include "effects/world/world_impl.hpp"

namespace plume {

void CheckpointAccess::save(const WorldImpl& w, ByteWriter& out) {
  out.u64(w.steps_taken_);
  out.f64(w.time_);
  out.f64(w.pending_);
  out.f64(w.dropped_);
  out.u64(w.events_dropped_);
  save_scene_collider_poses(w.colliders_, w.collider_turns_, out);
  out.u64(w.templates_.size());
  for (const WorldImpl::Template& t : w.templates_) {
    out.text(t.name);
    out.u64(t.triggered);
  }
  out.u64(w.effects_.size());
  for (std::size_t s = 0; s < w.effects_.size(); ++s) {
    const WorldImpl::Slot& slot = w.slots_[s];
    out.text(w.effects_[s].name());
    out.u32(slot.generation);
    out.u8(slot.in_use ? 1 : 0);
    out.u8(slot.culled ? 1 : 0);
    save(w.effects_[s], out);
  }
}

void CheckpointAccess::restore(WorldImpl& w, ByteReader& in) {
  w.steps_taken_ = static_cast<std::size_t>(in.u64());
  w.time_ = in.f64();
  w.pending_ = in.f64();
  w.dropped_ = in.f64();
  w.events_dropped_ = in.u64();
  // Before the instances are built again: they take the scene's colliders as they are now.
  restore_scene_collider_poses(w.colliders_, w.collider_turns_, in);
  // The triggered effects' instances, built in the order they were first triggered, so that
  // their slots fall where they were (an effect the host prepared with a description of its
  // own must be prepared again before the restore).
  const std::size_t templates = in.count(1);
  for (std::size_t i = 0; i < templates; ++i) {
    const std::string name = in.text();
    const std::uint64_t triggered = in.u64();
    try {
      w.template_for(name).triggered = triggered;
    } catch (const std::invalid_argument& error) {
      throw CheckpointError(std::string(error.what()) + ": not this scene's state");
    }
  }
  if (in.u64() != w.effects_.size()) {
    throw CheckpointError("another number of effects and instances than the scene has: not this scene's state");
  }
  for (std::size_t s = 0; s < w.effects_.size(); ++s) {
    WorldImpl::Slot& slot = w.slots_[s];
    const std::string name = in.text();
    if (name != w.effects_[s].name()) {
      throw CheckpointError("effect \"" + name + "\" where the scene has \"" + w.effects_[s].name() +
                            "\": not this scene's state");
    }
    slot.generation = in.u32();
    slot.in_use = in.u8() != 0;
    slot.culled = in.u8() != 0;
    restore(w.effects_[s], in);
  }
  if (in.left() != 0) throw CheckpointError("state left over after the last effect: not this scene's state");
  // Layers that do not step stand where the scene's copy is (their blueprints are not kept).
  for (std::size_t i = 0; i < w.colliders_.size(); ++i) {
    for (Effect& effect : w.effects_) effect.follow_collider(i, w.colliders_[i]);
  }
  // Events were read after the step that made them; the restored world starts with none.
  w.events_.clear();
  w.events_seen_ = 0;
  w.update_views();
}

}  // namespace plume
