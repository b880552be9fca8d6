#include "effects/cli/cached_frames.hpp"

#include <algorithm>

#include "effects/cache/cache_error.hpp"
#include "effects/cache/ply_cache.hpp"
#include "effects/cli/particle_cache_writer.hpp"
#include "effects/world/pool_view.hpp"
#include "effects/world/world_access.hpp"

namespace plume::cli {

namespace fs = std::filesystem;

CachedFrames::CachedFrames(const World& world, fs::path folder, std::uint64_t fingerprint)
    : folder_(std::move(folder)),
      fingerprint_(fingerprint),
      scene_colliders_(WorldAccess::impl(world).scene_colliders().begin(),
                       WorldAccess::impl(world).scene_colliders().end()),
      colliders_(scene_colliders_),
      step_seconds_(static_cast<float>(world.dt())) {
  // The World's effects in slot order, each name once (as the cache writer files them).
  for (const Effect& effect : WorldAccess::impl(world).effects()) {
    if (std::any_of(effects_.begin(), effects_.end(), [&](const EffectStyle& e) { return e.name == effect.name(); })) {
      continue;
    }
    EffectStyle& style = effects_.emplace_back(EffectStyle{effect.name(), {}});
    for (const EffectLayer& layer : effect.layers()) {
      LayerStyle& layer_style = style.layers.emplace_back(LayerStyle{&layer.blueprint, effect.blend(), {}});
      // A fixed set's springs, known from the start, as the World hands them out.
      if (!layer.system) continue;
      for (const DampedSpring& spring : layer.system->model().springs.springs()) {
        layer_style.springs.insert(layer_style.springs.end(), {spring.a, spring.b});
      }
    }
  }
  if (effects_.empty()) return;
  const fs::path first = file(effects_.front().name, 0);
  std::error_code error;
  if (!fs::exists(first, error)) {
    throw CacheError("cache \"" + first.string() + "\" is missing: \"" + folder_.string() +
                     "\" is not a PLY cache of this scene (plume simulate SCENE --cache DIR --cache-format ply)");
  }
  read_ply(first, frame_);
  if (frame_.fingerprint != fingerprint_) {
    throw CacheError("cache \"" + first.string() +
                     "\" is of another run: not of this scene with this dt, integrator and seed");
  }
  steps_apart_ = frame_.steps_apart;
  if (steps_apart_ == 0) throw CacheError("cache \"" + first.string() + "\": corrupt: frames 0 steps apart");
}

fs::path CachedFrames::file(const std::string& effect, std::uint64_t frame) const {
  return folder_ / cache_file_name(effect, frame, CacheFormat::ply);
}

std::uint64_t CachedFrames::longest_trail() const noexcept {
  std::uint64_t frames = 0;
  for (const EffectStyle& effect : effects_) {
    for (const LayerStyle& layer : effect.layers) {
      const TrailLook& trail = layer.blueprint->trail;
      if (trail.length > 1) frames = std::max<std::uint64_t>(frames, trail.length - 1);
    }
  }
  return frames;
}

std::span<const ParticleView> CachedFrames::at_step(std::uint64_t step) {
  views_.clear();
  std::size_t drawn = 0;
  for (const EffectStyle& effect : effects_) {
    const fs::path path = file(effect.name, step / steps_apart_);
    std::error_code error;
    if (!fs::exists(path, error)) {
      throw CacheError("cache \"" + path.string() + "\" is missing: the cache holds no frame at step " +
                       std::to_string(step) + " (did its plume simulate run that far?)");
    }
    read_ply(path, frame_);
    const auto refuse = [&](const std::string& what) { throw CacheError("cache \"" + path.string() + "\" " + what); };
    if (frame_.fingerprint != fingerprint_) refuse("is of another run: not of this scene with this dt, integrator and seed");
    if (frame_.effect != effect.name) refuse("holds effect \"" + frame_.effect + "\", not \"" + effect.name + "\"");
    if (frame_.steps_apart != steps_apart_ || frame_.step != step) {
      refuse("is at step " + std::to_string(frame_.step) + ", not at step " + std::to_string(step));
    }

    // The file's layers are those of the effect's with live particles, in the effect's order.
    std::size_t next_style = 0;
    for (std::size_t l = 0; l < frame_.layers.size(); ++l) {
      while (next_style < effect.layers.size() && effect.layers[next_style].blueprint->name != frame_.layers[l]) {
        ++next_style;
      }
      if (next_style == effect.layers.size()) {
        refuse("has layer \"" + frame_.layers[l] + "\", which effect \"" + effect.name +
               "\" of the scene does not have (in that order)");
      }
      const LayerStyle& style = effect.layers[next_style++];
      const std::string& layer_name = style.blueprint->name;
      const std::size_t first = frame_.layer_start[l], count = frame_.layer_start[l + 1] - first;
      if (count == 0) refuse("lists layer \"" + layer_name + "\" with no particles");
      if (!style.springs.empty() && *std::max_element(style.springs.begin(), style.springs.end()) >= count) {
        refuse("holds " + std::to_string(count) + " particles of layer \"" + layer_name +
               "\", fewer than the scene's springs join");
      }

      // Rows back into pool order: row r is the particle at pool_index[r].
      if (columns_.size() <= drawn) columns_.resize(drawn + 1);
      LayerColumns& columns = columns_[drawn++];
      const struct {
        Attribute attribute;
        const std::vector<float>* from;
      } pairs[] = {{Attribute::px, &frame_.x},      {Attribute::py, &frame_.y},        {Attribute::pz, &frame_.z},
                   {Attribute::vx, &frame_.vx},     {Attribute::vy, &frame_.vy},       {Attribute::vz, &frame_.vz},
                   {Attribute::red, &frame_.red},   {Attribute::green, &frame_.green}, {Attribute::blue, &frame_.blue},
                   {Attribute::alpha, &frame_.alpha}, {Attribute::size, &frame_.size}, {Attribute::age, &frame_.age}};
      const auto to = [&](Attribute a) -> std::vector<float>& { return columns.of[static_cast<std::size_t>(a)]; };
      for (const auto& pair : pairs) to(pair.attribute).assign(count, 0.0f);
      columns.id.assign(count, 0);
      placed_.assign(count, 0);
      for (std::size_t r = first; r < first + count; ++r) {
        const std::uint32_t at = frame_.pool_index[r];
        if (at >= count || placed_[at]) refuse("is corrupt: layer \"" + layer_name + "\" has a bad pool order");
        placed_[at] = 1;
        for (const auto& pair : pairs) to(pair.attribute)[at] = (*pair.from)[r];
        columns.id[at] = frame_.id[r];
      }

      // The view pool_view makes of such a pool: columns it lacks are empty.
      const ColumnGroup groups = style.blueprint->pool.groups;
      const auto column = [&](Attribute a) {
        return holds_column(groups, a) ? std::span<const float>(to(a)) : std::span<const float>{};
      };
      ParticleView view = columns_view(count, column, columns.id, style.blend);
      show_layer_look(effect.name, *style.blueprint, view);
      view.springs = style.springs;
      views_.push_back(view);
    }
  }
  return views_;
}

// Frames are read in order, so the colliders move on from the last frame's step; a step
// before it starts again from the scene's.
std::span<const ColliderView> CachedFrames::colliders_at_step(std::uint64_t step) {
  if (step < colliders_step_) {
    colliders_ = scene_colliders_;
    colliders_step_ = 0;
  }
  for (; colliders_step_ < step; ++colliders_step_) {
    for (Collider& c : colliders_) move_kinematically(c, step_seconds_);
  }
  collider_views_.update(colliders_);
  return collider_views_.views();
}

}  // namespace plume::cli
