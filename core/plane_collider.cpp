#include "core/plane_collider.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// The kernels are written branch-free, every case a select between values already computed,
// so that they vectorise: collisions run on every particle of every step, and most particles
// are nowhere near a plane. The restrict-qualified parameters say the columns never overlap.

void classify_kernel(const Plane& plane, std::size_t n, const float* __restrict x, const float* __restrict y,
                     const float* __restrict z, const float* __restrict vx, const float* __restrict vy,
                     const float* __restrict vz, std::uint32_t* __restrict contact) noexcept {
  const float nx = plane.normal.x(), ny = plane.normal.y(), nz = plane.normal.z();
  const float px = plane.point.x(), py = plane.point.y(), pz = plane.point.z();
  const float eps = plane.epsilon;
  for (std::size_t i = 0; i < n; ++i) {
    const float d0 = (x[i] - px) * nx + (y[i] - py) * ny + (z[i] - pz) * nz;
    const float vn0 = vx[i] * nx + vy[i] * ny + vz[i] * nz;
    // Rounding leaves a zeroed normal speed a few ulps off zero on tilted planes.
    const std::uint32_t in_front = d0 >= -eps ? kInFront : 0u;
    const std::uint32_t resting = ((d0 < eps) & (vn0 > -1e-6f)) ? kResting : 0u;
    contact[i] = in_front | resting;
  }
}

// Particles are tested for contact a group at a time: 16 floats are four SSE vectors.
constexpr std::size_t kGroup = 16;

// group(begin, count) over [0, n) in groups of kGroup. Full groups, all but a pool's last,
// run with their count known: their loops unroll and the copies back become plain stores.
template <class Group>
[[gnu::always_inline]] inline void for_each_group(std::size_t n, Group&& group) {
  std::size_t begin = 0;
  for (; begin + kGroup <= n; begin += kGroup) group(begin, kGroup);
  if (begin < n) group(begin, n - begin);
}

// A group's results, selected into a buffer, back to the six state columns. Stored straight
// back, x[i] = selected ? a : x[i] rewrites x[i]'s own value on one side, the compiler makes
// that a conditional store, and a loop with one does not vectorise.
[[gnu::always_inline]] inline void store_group(const float (&out)[6][kGroup], float* const (&columns)[6],
                                               std::size_t begin, std::size_t count) noexcept {
  for (std::size_t c = 0; c < 6; ++c) std::copy(out[c], out[c] + count, columns[c] + begin);
}

// Frictionless planes get their own instance, without the square root and the division.
template <bool kFriction>
unsigned collide_kernel(const Plane& plane, std::size_t n, const std::uint32_t* __restrict contact,
                        float* __restrict x, float* __restrict y, float* __restrict z, float* __restrict vxs,
                        float* __restrict vys, float* __restrict vzs) noexcept {
  const float nx = plane.normal.x(), ny = plane.normal.y(), nz = plane.normal.z();
  const float px = plane.point.x(), py = plane.point.y(), pz = plane.point.z();
  const float eps = plane.epsilon;
  const float restitution = plane.restitution;
  [[maybe_unused]] const float mu = plane.friction;
  const auto distance = [&](std::size_t i) { return (x[i] - px) * nx + (y[i] - py) * ny + (z[i] - pz) * nz; };
  unsigned touched = 0;
  float* const columns[6] = {x, y, z, vxs, vys, vzs};
  // The particles [group, group + count), count <= kGroup, through a buffer (store_group).
  const auto collide_group = [&](std::size_t group, std::size_t count) __attribute__((always_inline)) {
    // Most groups have no particle near the plane: a vectorised test of the whole group
    // skips them, and their stores, at the cost of computing d twice where one is near.
    std::uint32_t any_near = 0;
    for (std::size_t i = group; i < group + count; ++i) {
      any_near |= (contact[i] & kInFront) & (distance(i) < eps ? 1u : 0u);
    }
    if (any_near == 0) return;
    float out[6][kGroup];
    for (std::size_t g = 0; g < count; ++g) {
      const std::size_t i = group + g;
      const float xi = x[i], yi = y[i], zi = z[i];
      const float d = distance(i);
      const std::uint32_t c = contact[i];
      const std::uint32_t near = (c & kInFront) & (d < eps ? 1u : 0u);
      touched += near;
      // Behind the plane: project back onto it.
      const std::uint32_t behind = near & (d < 0.0f ? 1u : 0u);
      const float on_x = xi - d * nx, on_y = yi - d * ny, on_z = zi - d * nz;
      out[0][g] = behind ? on_x : xi;
      out[1][g] = behind ? on_y : yi;
      out[2][g] = behind ? on_z : zi;

      const float vx = vxs[i], vy = vys[i], vz = vzs[i];
      const float vn = vx * nx + vy * ny + vz * nz;
      const float bounce = (c & kResting) != 0 ? 0.0f : restitution;
      float tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;
      if constexpr (kFriction) {
        // Coulomb: the tangential speed drops by at most mu times the normal impulse.
        const float tangential = std::sqrt(tx * tx + ty * ty + tz * tz);
        const float impulse = (1.0f + bounce) * -vn;
        const float slowed = 1.0f - mu * impulse / std::max(tangential, 1e-30f);
        const float keep = tangential > mu * impulse ? slowed : 0.0f;
        tx *= keep;
        ty *= keep;
        tz *= keep;
      }
      // V' = V_T - k_r V_N
      const float rx = tx - bounce * vn * nx, ry = ty - bounce * vn * ny, rz = tz - bounce * vn * nz;
      const std::uint32_t respond = near & (vn < 0.0f ? 1u : 0u);
      out[3][g] = respond ? rx : vx;
      out[4][g] = respond ? ry : vy;
      out[5][g] = respond ? rz : vz;
    }
    store_group(out, columns, group, count);
  };
  for_each_group(n, collide_group);
  return touched;
}

// Static friction, after the response: a resting contact that friction brought to a
// standstill (its response is exactly zero, since a resting contact does not bounce) goes
// back to where the step began instead of keeping the a dt^2 the step moved it, with v = +0
// (the response's zeros carry the signs of the forces that made them: a held particle's state
// should not).
void hold_kernel(std::size_t n, const std::uint32_t* __restrict contact, float* __restrict x, float* __restrict y,
                 float* __restrict z, float* __restrict vx, float* __restrict vy, float* __restrict vz,
                 const float* __restrict x0, const float* __restrict y0, const float* __restrict z0) noexcept {
  const auto held = [&](std::size_t i) {
    const std::uint32_t still = ((vx[i] == 0.0f) & (vy[i] == 0.0f) & (vz[i] == 0.0f)) ? 1u : 0u;
    return still & ((contact[i] & kResting) != 0 ? 1u : 0u);
  };
  // As in collide_kernel: a vectorised test skips the groups where nothing is held (most,
  // outside a settled layer), and the selects of a group with a held particle go through a
  // buffer, so that neither loop has a conditional store.
  float* const columns[6] = {x, y, z, vx, vy, vz};
  const auto hold_group = [&](std::size_t group, std::size_t count) __attribute__((always_inline)) {
    std::uint32_t any_held = 0;
    for (std::size_t i = group; i < group + count; ++i) any_held |= held(i);
    if (any_held == 0) return;
    float out[6][kGroup];
    for (std::size_t g = 0; g < count; ++g) {
      const std::size_t i = group + g;
      const std::uint32_t h = held(i);
      out[0][g] = h ? x0[i] : x[i];
      out[1][g] = h ? y0[i] : y[i];
      out[2][g] = h ? z0[i] : z[i];
      out[3][g] = h ? 0.0f : vx[i];
      out[4][g] = h ? 0.0f : vy[i];
      out[5][g] = h ? 0.0f : vz[i];
    }
    store_group(out, columns, group, count);
  };
  for_each_group(n, hold_group);
}

}  // namespace

void classify_contacts(const Plane& plane, const ParticleSpan& s, std::uint32_t* contact) noexcept {
  classify_kernel(plane, s.n, s.x, s.y, s.z, s.vx, s.vy, s.vz, contact);
}

std::size_t collide(const Plane& plane, const std::uint32_t* contact, const ParticleSpan& s,
                    StepStart start) noexcept {
  if (!(plane.friction > 0.0f)) return collide_kernel<false>(plane, s.n, contact, s.x, s.y, s.z, s.vx, s.vy, s.vz);
  const std::size_t touched = collide_kernel<true>(plane, s.n, contact, s.x, s.y, s.z, s.vx, s.vy, s.vz);
  if (start.x != nullptr) hold_kernel(s.n, contact, s.x, s.y, s.z, s.vx, s.vy, s.vz, start.x, start.y, start.z);
  return touched;
}

}  // namespace plume
