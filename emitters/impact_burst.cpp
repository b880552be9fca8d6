#include "emitters/impact_burst.hpp"

#include <algorithm>

#include "core/random.hpp"
#include "emitters/burst_child.hpp"
#include "emitters/pool_capacity.hpp"
#include "emitters/spawn_draw.hpp"
#include "emitters/velocity_cone.hpp"

namespace plume {

std::size_t burst_impacts(const ImpactBurst& burst, std::span<const ContactEvent> impacts, ParticlePool& children,
                          std::uint64_t seed, std::uint64_t most) {
  const SpawnAttributes& a = burst.attributes;
  const float inverse_mass = 1.0f / a.mass;
  std::size_t spawned = 0;
  for (const ContactEvent& impact : impacts) {
    if (!(impact.speed >= burst.min_speed)) continue;
    const std::uint64_t asked = std::min<std::uint64_t>(burst.count, most - spawned);
    if (asked == 0) break;
    const SpawnRange range = children.spawn(asked);
    spawned += range.count;
    const std::uint64_t* serial = children.serial();
    for (std::size_t j = 0; j < range.count; ++j) {
      const std::size_t i = range.first + j;
      const auto draw = [&](SpawnDraw d) { return random_unit(seed, serial[i], key(d)); };
      const Vec3f v = burst.speed.at(draw(SpawnDraw::speed)) *
                      direction_in_cone(impact.normal, burst.spread, draw(SpawnDraw::direction_a),
                                        draw(SpawnDraw::direction_b));
      const Vec3f colour = a.colour_from + draw(SpawnDraw::colour) * (a.colour_to - a.colour_from);
      write_burst_child(children, i, impact.position, v, inverse_mass, colour, a, draw);
    }
  }
  return spawned;
}

std::uint64_t peak_impact_children(const Emitter& parent, const ImpactBurst& burst, double dt) {
  Emitter spray = parent;  // the parents' rate, over the children's lives
  spray.attributes.lifetime = burst.attributes.lifetime;
  const std::uint64_t parents = peak_live(spray, dt);
  const std::uint64_t cap = std::numeric_limits<std::uint64_t>::max() / 2;
  return parents > cap / std::max<std::uint64_t>(burst.count, 1) ? cap : parents * burst.count;
}

}  // namespace plume
