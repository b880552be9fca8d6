#pragma once
// Curl-noise turbulence (Bridson, Hourihan & Nordenstam 2007): a force field whose
// acceleration is the curl of a smooth procedural vector potential, a = A curl psi, so that
// div a = 0 exactly (the divergence of a curl vanishes) and particles swirl without bunching
// or spreading. f = m a.
//
// psi's three components are lattice value noises (lattice_noise.hpp) of p = (x - d t) / L
// that share one lattice cell per particle and one hash per cell corner: each corner's 32
// hash bits give three independent 10-bit values, one per component (a full-avalanche hash
// makes its bit fields independent). 1024 levels are ample for noise whose corner values
// are random anyway, and one hash instead of three per corner is most of the field's cost.
// With the analytic gradients g_k = grad psi_k (lattice units),
//   curl psi = (g_z.y - g_y.z, g_x.z - g_z.x, g_y.x - g_x.y).
// The pattern drifts with velocity d (turbulence carried by the mean flow, Taylor's frozen
// turbulence), L sets the size of the eddies and A their strength. Under a drag k (Drag,
// Wind) a particle of mass m settles to swirl at m a / k on top of the air's velocity, so
// A = k u / m gives eddies of speed about u.
//
// Evaluated every K steps (`every`), the field acts as a kick: on steps whose number is a
// multiple of K it applies K times its force, on the others none, so over K steps a particle
// receives the impulse K h m a(x, t) that K steps of h m a would give, to first order in
// K h (the multiple time stepping of Tuckerman, Berne and Martyna 1992, "Reversible
// multiple time scale molecular dynamics"). Its error is that of sampling a once in K h:
// a moves by |grad a| |v| K h over the interval, small where eddies are large and slow
// against the step, as the eddies of snow and smoke are against a 60 Hz frame; the cost of
// the field falls K-fold.
#include <algorithm>
#include <cstdint>

#include "core/lattice_noise.hpp"
#include "core/particle_block.hpp"
#include "core/vec3.hpp"

namespace plume {

struct CurlNoiseSample {
  float x, y, z;
};

namespace curl_noise_detail {

// A lattice cell's corner hashes along one axis and the fade weight and slope at p.
struct Axis {
  std::uint32_t h0, h1;
  float s, ds;
};

[[gnu::always_inline]] inline Axis axis(float p, std::uint32_t multiplier) noexcept {
  const LatticeCell c = lattice_cell(p);
  const std::uint32_t h0 = static_cast<std::uint32_t>(c.index) * multiplier;
  return {h0, h0 + multiplier, quintic_fade(c.offset), quintic_fade_slope(c.offset)};
}

// Component k's level at a corner with hash h: bits [10k + 2, 10k + 12), 0 to 1023. The
// corner's value in [-1, 1) is (level + 1/2) / 512 - 1, but a gradient only takes
// differences of corner values (the blend weights of each lerp sum to one), so the offset
// drops out and the gradient of the levels times 1/512 is the noise's (kLevelScale).
[[gnu::always_inline]] inline float corner_level(std::uint32_t h, int k) noexcept {
  return static_cast<float>(static_cast<std::int32_t>((h >> (10 * k + 2)) & 1023u));
}
inline constexpr float kLevelScale = 0x1.0p-9f;

// The corners' hashes h_abc (a, b, c: 0 or 1 along x, y, z) of the cell described by ax, ay,
// az, for seed s.
struct CornerHashes {
  std::uint32_t h000, h100, h010, h110, h001, h101, h011, h111;
};
[[gnu::always_inline]] inline CornerHashes corner_hashes(const Axis& ax, const Axis& ay, const Axis& az,
                                                         std::uint32_t s) noexcept {
  const std::uint32_t y0z0 = ay.h0 + az.h0 + s, y1z0 = ay.h1 + az.h0 + s;
  const std::uint32_t y0z1 = ay.h0 + az.h1 + s, y1z1 = ay.h1 + az.h1 + s;
  return {hash32(ax.h0 + y0z0), hash32(ax.h1 + y0z0), hash32(ax.h0 + y1z0), hash32(ax.h1 + y1z0),
          hash32(ax.h0 + y0z1), hash32(ax.h1 + y0z1), hash32(ax.h0 + y1z1), hash32(ax.h1 + y1z1)};
}

// The gradient of component k's levels in the cell.
[[gnu::always_inline]] inline CurlNoiseSample gradient(const Axis& ax, const Axis& ay, const Axis& az,
                                                       const CornerHashes& h, int k) noexcept {
  // Corner levels v_abc and their blends along x.
  const float v000 = corner_level(h.h000, k), v100 = corner_level(h.h100, k);
  const float v010 = corner_level(h.h010, k), v110 = corner_level(h.h110, k);
  const float v001 = corner_level(h.h001, k), v101 = corner_level(h.h101, k);
  const float v011 = corner_level(h.h011, k), v111 = corner_level(h.h111, k);
  const float d00 = v100 - v000, d10 = v110 - v010, d01 = v101 - v001, d11 = v111 - v011;
  const float x00 = v000 + ax.s * d00, x10 = v010 + ax.s * d10;
  const float x01 = v001 + ax.s * d01, x11 = v011 + ax.s * d11;
  // n = lerp_z(lerp_y(x_b0), lerp_y(x_b1)); each partial derivative replaces one blend
  // weight by its slope: d/dx (v0 + s(f)(v1 - v0)) = s'(f)(v1 - v0).
  const float y0 = x00 + ay.s * (x10 - x00), y1 = x01 + ay.s * (x11 - x01);
  const float dx0 = d00 + ay.s * (d10 - d00), dx1 = d01 + ay.s * (d11 - d01);
  const float dy0 = x10 - x00, dy1 = x11 - x01;
  return {ax.ds * (dx0 + az.s * (dx1 - dx0)), ay.ds * (dy0 + az.s * (dy1 - dy0)), az.ds * (y1 - y0)};
}

}  // namespace curl_noise_detail

// curl psi at lattice point p, for the potentials of one seed. |p| must stay below 2^31
// (lattice_cell).
[[gnu::always_inline]] inline CurlNoiseSample curl_of_noise(float px, float py, float pz,
                                                            std::uint32_t seed) noexcept {
  using namespace curl_noise_detail;
  const Axis ax = axis(px, kLatticeX), ay = axis(py, kLatticeY), az = axis(pz, kLatticeZ);
  const CornerHashes h = corner_hashes(ax, ay, az, seed);
  const CurlNoiseSample gx = gradient(ax, ay, az, h, 0);  // grad psi_x
  const CurlNoiseSample gy = gradient(ax, ay, az, h, 1);  // grad psi_y
  const CurlNoiseSample gz = gradient(ax, ay, az, h, 2);  // grad psi_z
  return {kLevelScale * (gz.y - gy.z), kLevelScale * (gx.z - gz.x), kLevelScale * (gy.x - gx.y)};
}

struct CurlNoise {
  float amplitude = 1.0f;         // A, m/s^2
  float scale = 1.0f;             // L, m: the eddies' size
  Vec3f drift{0.0f, 0.0f, 0.0f};  // d, m/s: how fast the pattern travels
  std::uint32_t seed = 1;
  std::uint32_t every = 1;        // K: steps between evaluations, each a kick of K steps' force (0 as 1)

  // Lattice coordinates are kept within +-2^30 so that float-to-int stays defined.
  static constexpr float kLatticeLimit = 0x1.0p30f;

  // The acceleration a(x, t) at one point, bit for bit what accumulate() applies at every = 1
  // (a kick applies every times it).
  [[nodiscard]] Vec3f acceleration(const Vec3f& x, double t) const {
    const Vec3f o = offset(t);
    const float inv = 1.0f / scale;
    const CurlNoiseSample c =
        curl_of_noise(clamp(x.x() * inv - o.x()), clamp(x.y() * inv - o.y()), clamp(x.z() * inv - o.z()), seed);
    return Vec3f(amplitude * c.x, amplitude * c.y, amplitude * c.z);
  }

  // Step number `step` of the system: a kick of K steps' force when K divides it, else nothing.
  void accumulate(ParticleBlock b, double t, std::uint64_t step) const {
    const std::uint32_t k = std::max(every, 1u);
    if (step % k != 0) return;
    // Locals: the stores below could alias members, never locals.
    const Vec3f o = offset(t);
    const float inv = 1.0f / scale, a = amplitude * static_cast<float>(k);
    const float ox = o.x(), oy = o.y(), oz = o.z();
    const std::uint32_t s = seed;
    for (std::size_t i = 0; i < b.n; ++i) {
      const CurlNoiseSample c =
          curl_of_noise(clamp(b.x[i] * inv - ox), clamp(b.y[i] * inv - oy), clamp(b.z[i] * inv - oz), s);
      const float m = b.mass[i];
      b.fx[i] += m * (a * c.x);
      b.fy[i] += m * (a * c.y);
      b.fz[i] += m * (a * c.z);
    }
  }

 private:
  // How far the pattern has drifted by time t, in lattice units: d t / L.
  [[nodiscard]] Vec3f offset(double t) const { return drift * static_cast<float>(t / scale); }
  static float clamp(float p) noexcept { return std::min(std::max(p, -kLatticeLimit), kLatticeLimit); }
};

}  // namespace plume
