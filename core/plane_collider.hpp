#pragma once
// Point-plane collisions as a post-step projection, after the lecture.
//
// A plane is a point P and a unit normal N; the solid is the half-space behind it. With
// d = (X - P) . N the signed distance and V_N = (N . V) N, V_T = V - V_N:
//   - detection: d < eps and N . V < 0 (near or behind the plane, and heading in);
//   - response: V' = V_T' - k_r V_N, where friction takes at most mu times the normal
//     impulse (1 + k_r)|N . V| off the tangential speed (Coulomb);
//   - a particle that began the step in contact (d0 < eps) without approaching the plane
//     (N . V0 >= 0, as after an earlier contact) and ends it heading in is in resting
//     contact: its normal velocity is removed with no bounce, so it neither sinks nor
//     jitters, whatever the step size;
//   - static friction: a resting contact that friction brings to a standstill goes back to
//     where the step began, given those positions (StepStart), so a particle held by
//     friction stays put instead of creeping by the a dt^2 the step moved it;
//   - any particle found behind the plane is put back on it. Detection looks at where the
//     step ended, so a step that crossed the plane at any speed is caught: no tunnelling.
// Particles that start the step behind the plane (d0 < -eps) are inside the solid and are
// left alone: a plane is one-sided.
#include <cstddef>
#include <cstdint>

#include "core/particle_span.hpp"
#include "core/vec3.hpp"

namespace plume {

struct Plane {
  Vec3f point{0.0f, 0.0f, 0.0f};
  Vec3f normal{0.0f, 1.0f, 0.0f};  // unit length
  float restitution = 0.5f;        // k_r in [0, 1]
  float friction = 0.0f;           // Coulomb coefficient mu >= 0
  float epsilon = 1e-3f;           // contact distance, metres
};

// What collide() needs to know of a particle's state when the step began, per plane.
enum ContactAtStart : std::uint32_t {
  kInsideSolid = 0,     // behind the plane by more than eps: one-sided, left alone
  kInFront = 1u << 0,   // in front of the plane or within eps of it
  kResting = 1u << 1,   // within eps and not approaching: a resting contact
};

// Classifies particles before the step: contact[i] for span particle i.
void classify_contacts(const Plane& plane, const ParticleSpan& before, std::uint32_t* contact) noexcept;

// Where the particles of a span were when the step began, for static friction.
struct StepStart {
  const float* x = nullptr;
  const float* y = nullptr;
  const float* z = nullptr;
};

// Applies one plane after the step to particles classified before it; returns how many were
// near or behind the plane. Without `start` (or on a frictionless plane) there is no static
// hold: a resting particle slowed to a stop keeps where the step left it.
std::size_t collide(const Plane& plane, const std::uint32_t* contact, const ParticleSpan& after,
                    StepStart start = {}) noexcept;

}  // namespace plume
