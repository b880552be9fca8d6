#include "core/colliders/plane_impacts.hpp"

#include <algorithm>

namespace plume {
namespace {

// As in the plane's response kernel, whole groups are tested for an impact first: most groups
// have none, and skip the per-particle work.
constexpr std::size_t kGroup = 16;

}  // namespace

void record_plane_impacts(const Plane& plane, std::uint32_t id, const std::uint32_t* contact,
                          const ParticleSpan& s, std::uint8_t* dying, const ContactSink& sink) noexcept {
  const Vec3f& n = plane.normal;
  const float eps = plane.epsilon;
  const auto distance = [&](std::size_t i) {
    return (s.x[i] - plane.point.x()) * n.x() + (s.y[i] - plane.point.y()) * n.y() + (s.z[i] - plane.point.z()) * n.z();
  };
  const auto normal_speed = [&](std::size_t i) { return s.vx[i] * n.x() + s.vy[i] * n.y() + s.vz[i] * n.z(); };
  const auto hits = [&](std::size_t i) {
    return (contact[i] & kInFront) != 0 && (contact[i] & kResting) == 0 && distance(i) < eps && normal_speed(i) < 0.0f;
  };
  for (std::size_t group = 0; group < s.n; group += kGroup) {
    const std::size_t end = std::min(s.n, group + kGroup);
    std::uint32_t any = 0;
    for (std::size_t i = group; i < end; ++i) any |= hits(i) ? 1u : 0u;
    if (any == 0) continue;
    for (std::size_t i = group; i < end; ++i) {
      if (dying[i] != 0 || !hits(i)) continue;
      const Vec3f position(s.x[i], s.y[i], s.z[i]);
      ParticleState state{position, {s.vx[i], s.vy[i], s.vz[i]}};
      const Impact impact{position - distance(i) * n, n, -normal_speed(i)};
      if (!react_to_impact(sink, i, id, impact, state, dying)) continue;
      s.x[i] = state.position.x();
      s.y[i] = state.position.y();
      s.z[i] = state.position.z();
      s.vx[i] = s.vy[i] = s.vz[i] = 0.0f;
    }
  }
}

}  // namespace plume
