#pragma once
// A handle to one of a scene's colliders (its top-level "colliders", by their "name"), for a
// host that moves a collider with a game object: World::find_collider, World::move_collider.
// The collider's index in the scene's list plus one, so the all-zero handle is null. A
// scene's colliders live as long as its World, so a handle never goes stale.
#include <cstdint>

namespace plume {

class ColliderHandle {
 public:
  constexpr ColliderHandle() = default;  // null
  constexpr explicit ColliderHandle(std::uint32_t index) : bits_(index + 1) {}

  [[nodiscard]] constexpr std::uint32_t index() const noexcept { return bits_ - 1; }
  constexpr explicit operator bool() const noexcept { return bits_ != 0; }
  friend constexpr bool operator==(ColliderHandle, ColliderHandle) = default;

 private:
  std::uint32_t bits_ = 0;
};

}  // namespace plume
