#include "emitters/death_burst.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "emitters/burst_child.hpp"
#include "emitters/spawn_draw.hpp"

namespace plume {
namespace {

// The golden angle, pi (3 - sqrt 5): successive lattice points turn by it about the axis.
constexpr float kGoldenAngle = 2.39996322972865332f;

// The j-th of n directions of a Fibonacci sphere: heights evenly spaced in (-1, 1), angles
// advancing by the golden angle, so every direction holds an equal share of the sphere.
Vec3f shell_direction(std::uint32_t j, std::uint32_t n, float turn) {
  const float y = 1.0f - (2.0f * static_cast<float>(j) + 1.0f) / static_cast<float>(n);
  const float ring = std::sqrt(std::max(0.0f, 1.0f - y * y));
  const float phi = static_cast<float>(j) * kGoldenAngle + turn;
  return Vec3f(ring * std::cos(phi), y, ring * std::sin(phi));
}

// The colour of a whole burst, for one unit random number u.
Vec3f burst_colour(const DeathBurst& burst, float u) {
  const SpawnAttributes& a = burst.attributes;
  if (burst.palette.empty()) return a.colour_from + u * (a.colour_to - a.colour_from);
  const auto pick = static_cast<std::size_t>(u * static_cast<float>(burst.palette.size()));
  return burst.palette[std::min(pick, burst.palette.size() - 1)];  // u < 1, but stay safe from rounding
}

}  // namespace

std::size_t burst_deaths(const DeathBurst& burst, std::span<const ParticleDeath> deaths, ParticlePool& children,
                         std::uint64_t seed, std::uint64_t most) {
  const SpawnAttributes& a = burst.attributes;
  const float inverse_mass = 1.0f / a.mass;
  std::size_t spawned = 0;
  for (const ParticleDeath& parent : deaths) {
    const std::uint64_t asked = std::min<std::uint64_t>(burst.count, most - spawned);
    if (asked == 0) break;
    // A burst cut short by the budget still covers the whole sphere, more sparsely.
    const auto shell = static_cast<std::uint32_t>(asked);
    const SpawnRange range = children.spawn(asked);
    spawned += range.count;
    const auto parent_draw = [&](SpawnDraw d) { return random_unit(seed, parent.serial, key(d)); };
    const float turn = 2.0f * std::numbers::pi_v<float> * parent_draw(SpawnDraw::shell_turn);
    const Vec3f colour = burst_colour(burst, parent_draw(SpawnDraw::shell_colour));
    const Vec3f inherited = burst.inherit * Vec3f(parent.vx, parent.vy, parent.vz);
    const std::uint64_t* serial = children.serial();
    for (std::size_t j = 0; j < range.count; ++j) {
      const std::size_t i = range.first + j;
      const auto draw = [&](SpawnDraw d) { return random_unit(seed, serial[i], key(d)); };
      const Vec3f v = burst.speed.at(draw(SpawnDraw::speed)) *
                          shell_direction(static_cast<std::uint32_t>(j), shell, turn) +
                      inherited;
      write_burst_child(children, i, Vec3f(parent.x, parent.y, parent.z), v, inverse_mass, colour, a, draw);
    }
  }
  return spawned;
}

}  // namespace plume
