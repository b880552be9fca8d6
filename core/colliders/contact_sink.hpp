#pragma once
// Where the collision pass reports impacts (contact_event.hpp) and how the particles react to
// them, for a span of particles: the colliders' narrow phase and the planes both report here.
#include <cstddef>
#include <cstdint>

#include "core/colliders/collider_contact.hpp"
#include "core/colliders/contact_buffer.hpp"

namespace plume {

struct ContactSink {
  ContactBuffer* buffer = nullptr;        // this worker's
  ContactReaction reaction;
  std::uint64_t first = 0;                // the pool index of the span's particle 0
  const std::uint64_t* serial = nullptr;  // the span's serials
  float* inverse_mass = nullptr;          // the span's, zeroed for particles that stick
};

// Records span particle i's impact on `collider` and applies the reaction to an impact at
// min_speed or faster: kill marks dying[i]; stick stops the particle dead where it hit
// (`state` placed at the impact point, still, and no force moves it again: inverse mass 0).
// Returns whether it stuck.
bool react_to_impact(const ContactSink& sink, std::size_t i, std::uint32_t collider, const Impact& impact,
                     ParticleState& state, std::uint8_t* dying) noexcept;

}  // namespace plume
