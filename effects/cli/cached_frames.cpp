#include "effects/cli/cached_frames.hpp"

#include <algorithm>

#include "effects/cache/cache_error.hpp"
#include "effects/cache/ply_cache.hpp"
#include "effects/cli/particle_cache_writer.hpp"
#include "effects/world/world_access.hpp"

namespace plume::cli {

namespace fs = std::filesystem;

CachedFrames::CachedFrames(const World& world, fs::path folder, std::uint64_t fingerprint)
    : folder_(std::move(folder)), fingerprint_(fingerprint) {
  // The World's effects in slot order, each name once (as the cache writer files them).
  for (const Effect& effect : WorldAccess::impl(world).effects()) {
    if (std::any_of(effects_.begin(), effects_.end(), [&](const EffectStyle& e) { return e.name == effect.name(); })) {
      continue;
    }
    EffectStyle& style = effects_.emplace_back(EffectStyle{effect.name(), {}});
    for (const EffectLayer& layer : effect.layers()) {
      LayerStyle& layer_style = style.layers.emplace_back(LayerStyle{
          layer.blueprint.name, effect.blend(), layer.blueprint.stretch, layer.blueprint.sprite,
          layer.blueprint.lit, layer.blueprint.trail, layer.blueprint.pool.groups, {}});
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
      if (layer.trail.length > 1) frames = std::max<std::uint64_t>(frames, layer.trail.length - 1);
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
      while (next_style < effect.layers.size() && effect.layers[next_style].layer != frame_.layers[l]) ++next_style;
      if (next_style == effect.layers.size()) {
        refuse("has layer \"" + frame_.layers[l] + "\", which effect \"" + effect.name +
               "\" of the scene does not have (in that order)");
      }
      const LayerStyle& style = effect.layers[next_style++];
      const std::size_t first = frame_.layer_start[l], count = frame_.layer_start[l + 1] - first;
      if (count == 0) refuse("lists layer \"" + style.layer + "\" with no particles");
      if (!style.springs.empty() && *std::max_element(style.springs.begin(), style.springs.end()) >= count) {
        refuse("holds " + std::to_string(count) + " particles of layer \"" + style.layer +
               "\", fewer than the scene's springs join");
      }

      // Rows back into pool order: row r is the particle at pool_index[r].
      if (columns_.size() <= drawn) columns_.resize(drawn + 1);
      LayerColumns& columns = columns_[drawn++];
      const struct {
        std::vector<float>* to;
        const std::vector<float>* from;
      } pairs[] = {{&columns.x, &frame_.x},         {&columns.y, &frame_.y},       {&columns.z, &frame_.z},
                   {&columns.vx, &frame_.vx},       {&columns.vy, &frame_.vy},     {&columns.vz, &frame_.vz},
                   {&columns.red, &frame_.red},     {&columns.green, &frame_.green}, {&columns.blue, &frame_.blue},
                   {&columns.alpha, &frame_.alpha}, {&columns.size, &frame_.size}, {&columns.age, &frame_.age}};
      for (const auto& pair : pairs) pair.to->assign(count, 0.0f);
      columns.id.assign(count, 0);
      std::vector<bool> seen(count, false);
      for (std::size_t r = first; r < first + count; ++r) {
        const std::uint32_t at = frame_.pool_index[r];
        if (at >= count || seen[at]) refuse("is corrupt: layer \"" + style.layer + "\" has a bad pool order");
        seen[at] = true;
        for (const auto& pair : pairs) (*pair.to)[at] = (*pair.from)[r];
        columns.id[at] = frame_.id[r];
      }

      // The view pool_view makes of such a pool: columns it lacks are empty.
      const auto has = [&](ColumnGroup g) { return contains(style.groups, g); };
      const auto span = [](const std::vector<float>& v, bool present) {
        return present ? std::span<const float>(v) : std::span<const float>{};
      };
      ParticleView view;
      view.effect_name = effect.name;
      view.layer_name = style.layer;
      view.blend = style.blend;
      view.count = count;
      view.x = columns.x;
      view.y = columns.y;
      view.z = columns.z;
      view.vx = columns.vx;
      view.vy = columns.vy;
      view.vz = columns.vz;
      view.red = span(columns.red, has(ColumnGroup::colour));
      view.green = span(columns.green, has(ColumnGroup::colour));
      view.blue = span(columns.blue, has(ColumnGroup::colour));
      view.alpha = span(columns.alpha, has(ColumnGroup::colour));
      view.size = span(columns.size, has(ColumnGroup::size));
      view.age = span(columns.age, has(ColumnGroup::life));
      view.id = columns.id;
      view.springs = style.springs;
      view.stretch = style.stretch;
      view.sprite = style.sprite;
      view.lit = style.lit;
      view.trail = style.trail;
      views_.push_back(view);
    }
  }
  return views_;
}

}  // namespace plume::cli
