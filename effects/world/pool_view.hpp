#pragma once
// The public view of a pool's live particles: its columns as spans, empty where the pool
// has no such column.
#include <plume/particle_view.hpp>

#include "core/particle_pool.hpp"

namespace plume {

inline ParticleView pool_view(const ParticlePool& pool, BlendMode blend = BlendMode::alpha) {
  const auto live = [&](Attribute a) { return pool.has(a) ? pool.live(a) : std::span<const float>{}; };
  ParticleView view;
  view.blend = blend;
  view.count = pool.alive();
  view.x = pool.live(Attribute::px);
  view.y = pool.live(Attribute::py);
  view.z = pool.live(Attribute::pz);
  view.vx = pool.live(Attribute::vx);
  view.vy = pool.live(Attribute::vy);
  view.vz = pool.live(Attribute::vz);
  view.red = live(Attribute::red);
  view.green = live(Attribute::green);
  view.blue = live(Attribute::blue);
  view.alpha = live(Attribute::alpha);
  view.size = live(Attribute::size);
  view.age = live(Attribute::age);
  view.id = {pool.serial(), pool.alive()};
  return view;
}

}  // namespace plume
