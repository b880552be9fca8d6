#pragma once
// A plane's impacts over a step, for collision events and "on_collision", found before the
// plane's response (plane_collider.hpp) from what classify_contacts said at the step's start.
//
// As for colliders (contact_event.hpp), an impact is a contact heading in, N . V < 0, that
// was not resting already: near or behind the plane at the step's end (d < eps, having begun
// in front of it) without the resting flag. Its point is the particle's foot on the plane,
// X - d N (where the response puts one behind it); its speed is |N . V| before the response.
// Particles the sink's reaction sticks are placed there, still, before the response sees
// them (a still particle on the plane is left alone by it).
#include <cstdint>

#include "core/colliders/contact_sink.hpp"
#include "core/particle_span.hpp"
#include "core/plane_collider.hpp"

namespace plume {

// Reports the impacts on `plane` of the span's particles as collider `id` of the sink's
// events, and applies the sink's reaction (kills go to dying, one byte per particle).
void record_plane_impacts(const Plane& plane, std::uint32_t id, const std::uint32_t* contact,
                          const ParticleSpan& after, std::uint8_t* dying, const ContactSink& sink) noexcept;

}  // namespace plume
