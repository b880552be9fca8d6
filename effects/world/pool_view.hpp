#pragma once
// The public view of a layer's live particles: its columns as spans, empty where the layer
// has no such column, and the look its blueprint gives it. The World makes its views from
// its pools; `plume render --from-cache` makes the same views from the columns it reads.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <plume/particle_view.hpp>

#include "core/particle_pool.hpp"
#include "effects/presets/layer_blueprint.hpp"

namespace plume {

// The view of `count` particles whose column of attribute `a` is column(a) (an empty span
// where the layer has none), with ids `id`, drawn with `blend`.
template <class ColumnOf>
ParticleView columns_view(std::size_t count, const ColumnOf& column, std::span<const std::uint64_t> id,
                          BlendMode blend) {
  ParticleView view;
  view.blend = blend;
  view.count = count;
  view.x = column(Attribute::px);
  view.y = column(Attribute::py);
  view.z = column(Attribute::pz);
  view.vx = column(Attribute::vx);
  view.vy = column(Attribute::vy);
  view.vz = column(Attribute::vz);
  view.red = column(Attribute::red);
  view.green = column(Attribute::green);
  view.blue = column(Attribute::blue);
  view.alpha = column(Attribute::alpha);
  view.size = column(Attribute::size);
  view.age = column(Attribute::age);
  view.id = id;
  return view;
}

inline ParticleView pool_view(const ParticlePool& pool, BlendMode blend = BlendMode::alpha) {
  const auto live = [&](Attribute a) { return pool.has(a) ? pool.live(a) : std::span<const float>{}; };
  return columns_view(pool.alive(), live, {pool.serial(), pool.alive()}, blend);
}

// What the scene says of how a layer is drawn, beyond its particles: its names, streaks,
// sprite texture, light and trail.
inline void show_layer_look(std::string_view effect_name, const LayerBlueprint& layer, ParticleView& view) {
  view.effect_name = effect_name;
  view.layer_name = layer.name;
  view.stretch = layer.stretch;
  view.sprite = layer.sprite;
  view.lit = layer.lit;
  view.trail = layer.trail;
}

}  // namespace plume
