#include "core/colliders/collider_contact.hpp"

#include "core/colliders/signed_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// Rounding leaves a zeroed normal speed a few ulps off zero on tilted surfaces.
constexpr float kStillNormalSpeed = 1e-6f;

struct Contact {
  Vec3f point;   // where the particle is placed
  Vec3f normal;
  Vec3f hit;     // where its step met the surface
};

// Where the step meets the surface, if it does.
bool find_contact(const Collider& c, const Vec3f& p0, const Vec3f& p, Contact& contact) noexcept {
  const Vec3f s = p - p0;
  // A level set's phi falls by at most |s|_1 along the step (level_set.hpp): one lookup
  // settles a step that stays further than that from its surface.
  const bool is_level_set = std::holds_alternative<LevelSet>(c.shape);
  if (is_level_set && signed_distance(c, p0) > c.epsilon + s.lpNorm<1>()) return false;
  const float t = segment_entry(c, p0, s);
  if (t <= 1.0f) {
    const Vec3f hit = p0 + t * s;
    const Vec3f normal = surface_distance(c, hit).normal;
    const Vec3f rest = (1.0f - t) * s;
    // Only the rest's way in is taken out: a step that starts on the surface and leaves it
    // (just bounced, placed on it last step) goes its whole way.
    Vec3f point = hit + rest - std::min(rest.dot(normal), 0.0f) * normal;
    const SurfaceDistance there = surface_distance(c, point);
    if (there.distance < 0.0f) point -= there.distance * there.normal;
    contact = {point, normal, hit};
    return true;
  }
  // Most steps end far from the surface: a level set's distance alone decides, as its normal
  // costs six more lookups; the other shapes give the distance and the normal at once.
  if (is_level_set && !(signed_distance(c, p) < c.epsilon)) return false;
  const SurfaceDistance end = surface_distance(c, p);
  if (!(end.distance < c.epsilon)) return false;
  contact = {p, end.normal, p};
  return true;
}

Vec3f surface_velocity(const Collider& c, const Vec3f& point) noexcept {
  if (c.angular_velocity == Vec3f::Zero()) return c.velocity;  // most colliders: no need of the centre
  return c.velocity + c.angular_velocity.cross(point - centre(c.shape));
}

}  // namespace

ContactResult collide_particle(const Collider& c, const Vec3f& displacement, const ParticleState& start,
                               ParticleState& now, Impact* impact, bool* impacted) noexcept {
  const Vec3f p0 = start.position + displacement;
  Contact contact;
  if (!find_contact(c, p0, now.position, contact)) return ContactResult::none;
  const Vec3f surface = surface_velocity(c, contact.point);
  const Vec3f relative = now.velocity - surface;
  const Vec3f& n = contact.normal;
  const float vn = n.dot(relative);
  const auto report = [&] {
    if (impact == nullptr) return;
    *impact = {contact.hit, n, std::max(0.0f, -vn)};
    *impacted = true;
  };
  if (c.kill) {
    report();
    return ContactResult::killed;
  }
  now.position = contact.point;
  if (!(vn < 0.0f)) return ContactResult::touched;

  const SurfaceDistance began = surface_distance(c, p0);
  const bool resting =
      began.distance < c.epsilon && began.normal.dot(start.velocity - surface_velocity(c, p0)) > -kStillNormalSpeed;
  const float bounce = resting ? 0.0f : c.restitution;
  if (!resting) report();
  Vec3f tangential = relative - vn * n;
  if (c.friction > 0.0f) {
    const float speed = tangential.norm();
    const float impulse = (1.0f + bounce) * -vn;
    tangential *= speed > c.friction * impulse ? 1.0f - c.friction * impulse / speed : 0.0f;
  }
  const Vec3f response = tangential - bounce * vn * n;
  now.velocity = response + surface;
  if (resting && c.friction > 0.0f && response == Vec3f::Zero()) now.position = p0;
  return ContactResult::touched;
}

}  // namespace plume
