#pragma once
// Curl-noise turbulence (Bridson, Hourihan & Nordenstam 2007): a force field whose
// acceleration is the curl of a smooth procedural vector potential, a = A curl psi, so that
// div a = 0 exactly (the divergence of a curl vanishes) and particles swirl without bunching
// or spreading. f = m a.
//
// psi's three components are independent lattice value noises (lattice_noise.hpp) of
// p = (x - d t) / L, sharing one lattice cell per particle and differing in their hash seed.
// With the analytic gradients g_k = grad psi_k (lattice units),
//   curl psi = (g_z.y - g_y.z, g_x.z - g_z.x, g_y.x - g_x.y).
// The pattern drifts with velocity d (turbulence carried by the mean flow, Taylor's frozen
// turbulence), L sets the size of the eddies and A their strength. Under a drag k (Drag,
// Wind) a particle of mass m settles to swirl at m a / k on top of the air's velocity, so
// A = k u / m gives eddies of speed about u.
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

// The gradient of one value noise (seed s) in the cell described by ax, ay, az.
[[gnu::always_inline]] inline CurlNoiseSample gradient(const Axis& ax, const Axis& ay, const Axis& az,
                                                       std::uint32_t s) noexcept {
  const auto corner = [s](std::uint32_t hx, std::uint32_t hy, std::uint32_t hz) {
    return hash_to_signed_unit(hash32(hx + hy + hz + s));
  };
  // Corner values v_abc (a, b, c: 0 or 1 along x, y, z) and their blends along x.
  const float v000 = corner(ax.h0, ay.h0, az.h0), v100 = corner(ax.h1, ay.h0, az.h0);
  const float v010 = corner(ax.h0, ay.h1, az.h0), v110 = corner(ax.h1, ay.h1, az.h0);
  const float v001 = corner(ax.h0, ay.h0, az.h1), v101 = corner(ax.h1, ay.h0, az.h1);
  const float v011 = corner(ax.h0, ay.h1, az.h1), v111 = corner(ax.h1, ay.h1, az.h1);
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

// curl psi at lattice point p, for potentials seeded seed, seed + 1, seed + 2.
// |p| must stay below 2^31 (lattice_cell).
[[gnu::always_inline]] inline CurlNoiseSample curl_of_noise(float px, float py, float pz,
                                                            std::uint32_t seed) noexcept {
  using namespace curl_noise_detail;
  const Axis ax = axis(px, kLatticeX), ay = axis(py, kLatticeY), az = axis(pz, kLatticeZ);
  const CurlNoiseSample gx = gradient(ax, ay, az, seed);      // grad psi_x
  const CurlNoiseSample gy = gradient(ax, ay, az, seed + 1);  // grad psi_y
  const CurlNoiseSample gz = gradient(ax, ay, az, seed + 2);  // grad psi_z
  return {gz.y - gy.z, gx.z - gz.x, gy.x - gx.y};
}

struct CurlNoise {
  float amplitude = 1.0f;         // A, m/s^2
  float scale = 1.0f;             // L, m: the eddies' size
  Vec3f drift{0.0f, 0.0f, 0.0f};  // d, m/s: how fast the pattern travels
  std::uint32_t seed = 1;

  // Lattice coordinates are kept within +-2^30 so that float-to-int stays defined.
  static constexpr float kLatticeLimit = 0x1.0p30f;

  // The acceleration a(x, t) at one point, bit for bit what accumulate() applies.
  [[nodiscard]] Vec3f acceleration(const Vec3f& x, double t) const {
    const Vec3f o = offset(t);
    const float inv = 1.0f / scale;
    const CurlNoiseSample c =
        curl_of_noise(clamp(x.x() * inv - o.x()), clamp(x.y() * inv - o.y()), clamp(x.z() * inv - o.z()), seed);
    return Vec3f(amplitude * c.x, amplitude * c.y, amplitude * c.z);
  }

  void accumulate(ParticleBlock b, double t) const {
    // Locals: the stores below could alias members, never locals.
    const Vec3f o = offset(t);
    const float inv = 1.0f / scale, a = amplitude;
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
