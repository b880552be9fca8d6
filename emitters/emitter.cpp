#include "emitters/emitter.hpp"

#include "core/random.hpp"
#include "emitters/spawn_draw.hpp"

namespace plume {

std::size_t spawn_particles(const Emitter& emitter, ParticlePool& pool, std::uint64_t count,
                            const EmitterPlacement& placement, std::uint64_t seed) {
  const SpawnRange range = pool.spawn(count);
  const std::uint64_t* serial = pool.serial();
  const SpawnAttributes& a = emitter.attributes;
  const float inverse_mass = 1.0f / a.mass;
  for (std::size_t i = range.first; i < range.first + range.count; ++i) {
    const auto draw = [&](SpawnDraw d) { return random_unit(seed, serial[i], key(d)); };
    const Vec3f x = placement.origin + sample_shape(emitter.shape, draw(SpawnDraw::shape_a),
                                                    draw(SpawnDraw::shape_b), draw(SpawnDraw::shape_c));
    const Vec3f v = emitter.velocity.sample(draw(SpawnDraw::direction_a), draw(SpawnDraw::direction_b),
                                            draw(SpawnDraw::speed), placement.velocity);
    pool.column(Attribute::px)[i] = x.x();
    pool.column(Attribute::py)[i] = x.y();
    pool.column(Attribute::pz)[i] = x.z();
    pool.column(Attribute::vx)[i] = v.x();
    pool.column(Attribute::vy)[i] = v.y();
    pool.column(Attribute::vz)[i] = v.z();
    pool.column(Attribute::inverse_mass)[i] = inverse_mass;
    if (pool.has(Attribute::lifetime)) pool.column(Attribute::lifetime)[i] = a.lifetime.at(draw(SpawnDraw::lifetime));
    if (pool.has(Attribute::red)) {
      const Vec3f c = a.colour_from + draw(SpawnDraw::colour) * (a.colour_to - a.colour_from);
      pool.column(Attribute::red)[i] = c.x();
      pool.column(Attribute::green)[i] = c.y();
      pool.column(Attribute::blue)[i] = c.z();
      pool.column(Attribute::alpha)[i] = a.alpha;
    }
    if (pool.has(Attribute::size)) pool.column(Attribute::size)[i] = a.size.at(draw(SpawnDraw::size));
  }
  return range.count;
}

}  // namespace plume
