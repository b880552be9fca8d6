#include "core/colliders/level_set.hpp"

#include "core/colliders/signed_distance.hpp"

#include <algorithm>
#include <cmath>

namespace plume {
namespace {

// The march never steps less than this, in voxels: it can miss only a dip into the solid
// shorter than that, which the trilinear field cannot hold anyway, and it ends on a path
// parallel to the surface in a bounded number of steps.
constexpr float kShortestStep = 0.25f;
constexpr int kMostSteps = 256;
// The bracket is at most the band's width of path: 2^-12 of it is far below a voxel.
constexpr int kBisections = 12;

// phi at a point of the lattice's frame, clamped into its box.
float phi_in_box(const LevelSetLattice& l, const Vec3f& q) noexcept {
  const Vec3f u = (q - l.lower) * (1.0f / l.voxel);  // one division, not three
  std::array<std::size_t, 3> cell{};
  std::array<float, 3> f{};
  for (int a = 0; a < 3; ++a) {
    const float last = static_cast<float>(l.counts[a] - 1);
    const float ua = std::clamp(u[a], 0.0f, last);
    cell[a] = std::min(static_cast<std::size_t>(ua), l.counts[a] - 2);
    f[a] = ua - static_cast<float>(cell[a]);
  }
  const std::size_t nx = l.counts[0], nxy = l.counts[0] * l.counts[1];
  const float* c = l.samples.data() + cell[2] * nxy + cell[1] * nx + cell[0];
  const auto along_x = [&](const float* row) { return row[0] + f[0] * (row[1] - row[0]); };
  const float y0 = along_x(c) + f[1] * (along_x(c + nx) - along_x(c));
  const float y1 = along_x(c + nxy) + f[1] * (along_x(c + nxy + nx) - along_x(c + nxy));
  return y0 + f[2] * (y1 - y0);
}

// Where p is in the lattice's frame.
Vec3f to_lattice(const LevelSet& s, const Vec3f& p) noexcept {
  return s.rotation.transpose() * (p - s.centre) + s.lattice->middle();
}

// The part [enter, leave] of q0 + t d, t in [0, 1], inside the box; false if none.
bool clip(const LevelSetLattice& l, const Vec3f& q0, const Vec3f& d, float& enter, float& leave) noexcept {
  enter = 0.0f;
  leave = 1.0f;
  const Vec3f hi = l.upper();
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0f) {
      if (q0[a] < l.lower[a] || q0[a] > hi[a]) return false;
      continue;
    }
    const float t0 = (l.lower[a] - q0[a]) / d[a], t1 = (hi[a] - q0[a]) / d[a];
    enter = std::max(enter, std::min(t0, t1));
    leave = std::min(leave, std::max(t0, t1));
  }
  return enter <= leave;
}

// The first t in [enter, leave] where sign * phi <= 0, by conservative advancement, then
// bisected between the last step outside and the first inside; kNoHit if none.
float march(const LevelSetLattice& l, const Vec3f& q0, const Vec3f& d, float enter, float leave, float sign) noexcept {
  const auto phi = [&](float t) { return sign * phi_in_box(l, q0 + t * d); };
  // |d phi / d t| <= |d|_1 (level_set.hpp).
  const float rate = d.lpNorm<1>();
  if (!(rate > 0.0f)) return phi(enter) <= 0.0f ? enter : kNoHit;  // a particle at rest
  const float shortest = kShortestStep * l.voxel / rate;
  float outside = enter;
  float t = enter;
  for (int k = 0; k < kMostSteps; ++k) {
    const float value = phi(t);
    if (value <= 0.0f) {
      if (t == enter) return t;
      float under = t;
      for (int b = 0; b < kBisections; ++b) {
        const float middle = 0.5f * (outside + under);
        (phi(middle) <= 0.0f ? under : outside) = middle;
      }
      return under;
    }
    // Where the field cannot reach zero before the segment leaves the box, it does not.
    if (value / rate > leave - t) return kNoHit;
    outside = t;
    t = std::min(leave, t + std::max(value / rate, shortest));
  }
  return kNoHit;
}

}  // namespace

LevelSet LevelSet::at_rest(std::shared_ptr<const LevelSetLattice> lattice) {
  LevelSet s;
  s.centre = lattice->middle();
  s.lattice = std::move(lattice);
  return s;
}

float level_set_distance(const LevelSet& s, const Vec3f& p) noexcept {
  const LevelSetLattice& l = *s.lattice;
  const Vec3f q = to_lattice(s, p);
  const Vec3f nearest = q.cwiseMax(l.lower).cwiseMin(l.upper());
  return (q - nearest).norm() + phi_in_box(l, nearest);
}

SurfaceDistance surface_distance(const LevelSet& s, const Vec3f& p) noexcept {
  const LevelSetLattice& l = *s.lattice;
  const Vec3f q = to_lattice(s, p);
  const Vec3f nearest = q.cwiseMax(l.lower).cwiseMin(l.upper());
  const float h = 0.5f * l.voxel;
  const Vec3f gradient((phi_in_box(l, nearest + Vec3f(h, 0, 0)) - phi_in_box(l, nearest - Vec3f(h, 0, 0))),
                       (phi_in_box(l, nearest + Vec3f(0, h, 0)) - phi_in_box(l, nearest - Vec3f(0, h, 0))),
                       (phi_in_box(l, nearest + Vec3f(0, 0, h)) - phi_in_box(l, nearest - Vec3f(0, 0, h))));
  const float length = gradient.norm();
  // Where the field is flat (deep inside or far out, at the band's clamp) any way is out: up.
  const Vec3f normal = length > 0.0f ? Vec3f(s.rotation * (gradient / length)) : Vec3f(0.0f, 1.0f, 0.0f);
  return {(q - nearest).norm() + phi_in_box(l, nearest), normal};
}

float segment_entry(const LevelSet& s, const Vec3f& p0, const Vec3f& step) noexcept {
  const Vec3f q0 = to_lattice(s, p0);
  const Vec3f d = s.rotation.transpose() * step;
  float enter, leave;
  if (!clip(*s.lattice, q0, d, enter, leave)) return kNoHit;
  return march(*s.lattice, q0, d, enter, leave, 1.0f);
}

float segment_exit(const LevelSet& s, const Vec3f& p0, const Vec3f& step) noexcept {
  const Vec3f q0 = to_lattice(s, p0);
  const Vec3f d = s.rotation.transpose() * step;
  float enter, leave;
  // Beyond the box is the container's solid: a segment that starts there is in it, one that
  // leaves the box has left the shape by then.
  if (!clip(*s.lattice, q0, d, enter, leave) || enter > 0.0f) return 0.0f;
  const float t = march(*s.lattice, q0, d, 0.0f, leave, -1.0f);
  return t == kNoHit && leave < 1.0f ? leave : t;
}

Aabb bounds(const LevelSet& s) noexcept {
  const LevelSetLattice& l = *s.lattice;
  const Vec3f half = 0.5f * (l.upper() - l.lower);
  const Vec3f reach = s.rotation.cwiseAbs() * half;
  return {s.centre - reach, s.centre + reach};
}

}  // namespace plume
