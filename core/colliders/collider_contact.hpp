#pragma once
// One particle's step against one collider: the narrow phase and the lecture's response.
//
// The collider moved by D during the step, so the step is taken in the collider's frame at
// the step's end: from p0 + D to p. Then:
//   - contact: where that segment first enters the solid, c = p0' + t s (the whole step is
//     tested, so a step at any speed that crosses the collider is caught), or, failing that,
//     the end p if it is within epsilon of the surface;
//   - placement: the particle goes to c plus what is left of its step along the tangent
//     plane there (so it slides) and away from the surface (a step that starts on it and
//     leaves is not held), put back on the surface if that lies inside the solid;
//   - response at the contact normal N, relative to the surface velocity
//     V_s = v + w x (c - centre): with V = v - V_s, V_N = (N . V) N, V_T = V - V_N,
//       V' = V_T' - k_r V_N,   |V_T'| = max(0, |V_T| - mu (1 + k_r) |N . V|)   (Coulomb),
//     and v' = V' + V_s, for a particle heading in (N . V < 0);
//   - resting contact: a particle that began the step within epsilon of the surface without
//     approaching it does not bounce (k_r = 0), so it neither sinks nor jitters; one that
//     friction brings to a standstill stays where it began (static friction);
//   - kill: a particle that touches a drain is only reported, for the caller to remove;
//   - impact: a contact heading in (N . V < 0) that is not a resting one, or any touch of a
//     drain, is described in `impact` when asked for (contact_event.hpp): the contact point,
//     N and the speed of impact |N . V| before the response.
#include "core/colliders/collider.hpp"

namespace plume {

enum class ContactResult { none, touched, killed };

struct ParticleState {
  Vec3f position;
  Vec3f velocity;
};

// Where and how hard a particle hit.
struct Impact {
  Vec3f point;
  Vec3f normal;
  float speed;
};

// `start` is the particle at the step's beginning, `now` at its end, updated in place. With
// `impact` given, true is written to `impacted` and the impact to `impact` when there was one.
ContactResult collide_particle(const Collider& collider, const Vec3f& displacement, const ParticleState& start,
                               ParticleState& now, Impact* impact = nullptr, bool* impacted = nullptr) noexcept;

}  // namespace plume
