#include "systems/interaction_step.hpp"

#include <cmath>

#include "core/forces/interaction_kernels.hpp"
#include "core/parallel.hpp"

namespace plume {

InteractionStep::InteractionStep(std::size_t capacity, bool may_reorder)
    : ax_(capacity), ay_(capacity), az_(capacity), may_reorder_(may_reorder) {
  grid_.reserve(capacity);
  if (may_reorder_) {
    column_scratch_.reset(capacity);
    serial_scratch_.reset(capacity);
  }
}

void InteractionStep::kick(std::span<const InteractionForce> forces, ParticlePool& pool, float h) {
  if (forces.empty() || pool.alive() == 0) return;
  float radius = 0.0f;
  for (const InteractionForce& f : forces) radius = std::max(radius, interaction_radius(f));
  grid_.build({pool.alive(), pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz),
               pool.serial()},
              radius);
  if (may_reorder_ && kicks_ % kReorderEvery == 0) {
    pool.permute(grid_.order(), column_scratch_, serial_scratch_);
    grid_.follow_permuted_pool();
  }
  ++kicks_;
  const InteractionInputs in{pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz),
                             pool.column(Attribute::vx), pool.column(Attribute::vy), pool.column(Attribute::vz),
                             pool.column(Attribute::inverse_mass), pool.serial()};
  gather(forces, in);
  apply(h, speed_limit(forces), pool);
}

// Each particle sums its forces in list order into its own slot.
void InteractionStep::gather(std::span<const InteractionForce> forces, const InteractionInputs& in) {
  grid_.for_each_particle([&](std::size_t i, std::size_t slot) {
    Acceleration sum;
    for (const InteractionForce& force : forces) {
      const Acceleration a = std::visit([&](const auto& f) { return plume::gather(f, i, slot, grid_, in); }, force);
      sum.x += a.x;
      sum.y += a.y;
      sum.z += a.z;
    }
    ax_[i] = sum.x;
    ay_[i] = sum.y;
    az_[i] = sum.z;
  });
}

// v += h a, then |v| <= max_speed (a boid steers, it does not accelerate without bound).
void InteractionStep::apply(float h, float max_speed, ParticlePool& pool) {
  float* vx = pool.column(Attribute::vx);
  float* vy = pool.column(Attribute::vy);
  float* vz = pool.column(Attribute::vz);
  const bool limited = std::isfinite(max_speed);
  parallel_blocks(pool.alive(), kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      float ux = vx[i] + h * ax_[i], uy = vy[i] + h * ay_[i], uz = vz[i] + h * az_[i];
      if (limited) {
        const float speed2 = ux * ux + uy * uy + uz * uz;
        if (speed2 > max_speed * max_speed) {
          const float scale = max_speed / std::sqrt(speed2);
          ux *= scale;
          uy *= scale;
          uz *= scale;
        }
      }
      vx[i] = ux;
      vy[i] = uy;
      vz[i] = uz;
    }
  });
}

}  // namespace plume
