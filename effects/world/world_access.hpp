#pragma once
// Plume's own way past the public World to the WorldImpl behind it, for the preset tests
// that check a pool's columns (ages, lifetimes) a host never sees.
#include <plume/world.hpp>

#include "effects/world/world_impl.hpp"

namespace plume {

struct WorldAccess {
  static const WorldImpl& impl(const World& world) noexcept { return *world.impl_; }
  // For restoring a checkpoint into a World (effects/checkpoint).
  static WorldImpl& impl(World& world) noexcept { return *world.impl_; }
};

}  // namespace plume
