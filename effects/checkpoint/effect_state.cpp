// An Effect's state in a checkpoint (checkpoint_access.hpp says what is kept).
#include <string>
#include <vector>

#include "effects/checkpoint/checkpoint_access.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/vec3_bytes.hpp"
#include "effects/checkpoint/collider_poses.hpp"
#include "effects/checkpoint/pool_state.hpp"
#include "effects/world/effect.hpp"
#include "systems/spring_history.hpp"

namespace plume {
namespace {


// BDF2's state one step back (spring meshes): its step and six columns by particle index.
void save_history(const SpringHistory& history, ByteWriter& out) {
  out.f64(history.step);
  out.u64(history.x.size());
  for (const std::vector<float>* c : {&history.x, &history.y, &history.z, &history.vx, &history.vy, &history.vz}) {
    out.floats(*c);
  }
}

void restore_history(SpringHistory& history, std::size_t capacity, ByteReader& in) {
  history.step = in.f64();
  const std::size_t particles = in.count(6 * sizeof(float));
  if (particles > capacity) throw CheckpointError("a BDF2 history longer than its pool (damaged)");
  history.resize(particles);
  for (std::vector<float>* c : {&history.x, &history.y, &history.z, &history.vx, &history.vy, &history.vz}) {
    in.floats(*c);
  }
}

void save_system(const ParticleSystem& system, ByteWriter& out) {
  out.f64(system.time());
  out.u64(system.particle_steps());
  out.u64(system.steps());
  save_pool(system.pool(), out);
  const std::span<const double> warm = system.implicit_warm_start();
  out.u64(warm.size());
  out.doubles(warm);
  save_history(system.spring_history(), out);
  save_collider_poses(system.model().colliders, out);
}

void restore_system(ParticleSystem& system, ByteReader& in) {
  const double time = in.f64();
  const std::uint64_t particle_steps = in.u64();
  const std::uint64_t steps = in.u64();
  system.restore_clock(time, particle_steps, steps);
  restore_pool(system.pool(), in);
  std::vector<double> warm(in.count(8));
  in.doubles(warm);
  if (!system.restore_implicit_warm_start(warm)) {
    throw CheckpointError("an implicit solver's warm start that does not fit the pool: not this scene's state");
  }
  restore_history(system.spring_history(), system.pool().capacity(), in);
  restore_collider_poses(system.colliders(), in);
}

}  // namespace

void CheckpointAccess::save(const Effect& e, ByteWriter& out) {
  out.u8(static_cast<std::uint8_t>(e.stage_));
  out.f64(e.time_);
  out.f64(e.anchor_time_);
  put_vec3(out, e.placement_.position);
  put_vec3(out, e.placement_.velocity);
  out.f64(e.placement_.start);
  out.f64(e.placement_.end);
  out.u64(e.budget_limited_);
  out.u64(e.spawned_);
  out.u64(e.peak_alive_);
  out.u64(e.released_overflow_);
  out.u64(e.released_particle_steps_);
  out.u64(e.layers_.size());
  for (const EffectLayer& layer : e.layers_) {
    out.u64(layer.seed);
    out.u8(layer.schedule ? 1 : 0);
    if (layer.schedule) {
      out.f64(layer.schedule->rate().rate());
      out.f64(layer.schedule->rate().carry());
    }
    out.u8(layer.system ? 1 : 0);
    if (layer.system) save_system(*layer.system, out);
  }
}

void CheckpointAccess::restore(Effect& e, ByteReader& in) {
  const auto mismatch = [&](const std::string& what) {
    throw CheckpointError("effect \"" + e.name_ + "\": " + what + ": not this scene's state");
  };
  const std::uint8_t stage = in.u8();
  if (stage > static_cast<std::uint8_t>(Effect::Stage::finished)) mismatch("an unknown stage");
  e.time_ = in.f64();
  e.anchor_time_ = in.f64();
  get_vec3(in, e.placement_.position);
  get_vec3(in, e.placement_.velocity);
  e.placement_.start = in.f64();
  e.placement_.end = in.f64();
  e.budget_limited_ = in.u64();
  e.spawned_ = in.u64();
  e.peak_alive_ = static_cast<std::size_t>(in.u64());
  e.released_overflow_ = in.u64();
  e.released_particle_steps_ = in.u64();
  if (in.u64() != e.layers_.size()) mismatch("another number of layers");
  for (EffectLayer& layer : e.layers_) {
    layer.seed = in.u64();
    if ((in.u8() != 0) != layer.schedule.has_value()) mismatch("an emitter where the scene has none, or none where it has one");
    if (layer.schedule) {
      const double rate = in.f64();
      const double carry = in.f64();
      layer.schedule->rate().restore(rate, carry);
    }
    const bool has_system = in.u8() != 0;
    // A preset's pools exist while it runs (and always, once it is reusable); a pool the
    // checkpoint holds is allocated here as the step that started the effect did.
    if (has_system && !layer.system) e.allocate();
    if (has_system != layer.system.has_value()) mismatch("a pool where the scene builds none, or none where it does");
    if (has_system) restore_system(*layer.system, in);
  }
  e.stage_ = static_cast<Effect::Stage>(stage);
}

}  // namespace plume
