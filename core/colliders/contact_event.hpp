#pragma once
// An impact of a particle on a collider, as the collision step found it, and what the
// particle does about it.
//
// An impact is a contact in which the particle heads into the surface (N . V < 0, with V
// its velocity relative to the surface's) and was not resting on it already (a resting
// contact is not news: it would report every step), or any touch of a drain. Its speed is
// the normal speed of impact |N . V| before the response.
#include <cstdint>

#include "core/vec3.hpp"

namespace plume {

struct ContactEvent {
  std::uint64_t particle = 0;  // the particle's index in its pool during the step
  std::uint32_t collider = 0;  // the collider's index in its set; past its end, plane
                               // (collider - set size) of the system's planes
  float speed = 0.0f;          // |N . V| relative to the surface, m/s
  Vec3f position{0.0f, 0.0f, 0.0f};  // the contact point on the surface
  Vec3f normal{0.0f, 1.0f, 0.0f};    // the surface's unit normal there, towards the particle
  std::uint64_t serial = 0;          // the particle's spawn serial
};

// The order events are kept and merged in: by particle index, then collider, which is the
// pool's order whatever the threads did (a particle meets each collider and plane at most
// once a step).
[[nodiscard]] constexpr bool comes_before(const ContactEvent& a, const ContactEvent& b) noexcept {
  return a.particle < b.particle || (a.particle == b.particle && a.collider < b.collider);
}

// What a particle does on an impact at min_speed or faster (an effect's "on_collision"):
// dies (kill), or stops dead and stays where it landed (stick: velocity zeroed, inverse mass
// zeroed so no force moves it again). Slower impacts only bounce.
struct ContactReaction {
  float min_speed = 0.0f;
  bool kill = false;
  bool stick = false;
};

}  // namespace plume
