#pragma once
// One child of a burst (a death's or an impact's) written into its pool: where it starts,
// its velocity and mass, and those of the lifetime, colour and size columns the pool has,
// drawn from the burst's attributes by the child's own draws, so any thread writes it alike.
#include <cstddef>

#include "core/particle_pool.hpp"
#include "core/vec3.hpp"
#include "emitters/spawn_attributes.hpp"
#include "emitters/spawn_draw.hpp"

namespace plume {

template <class Draw>
void write_burst_child(ParticlePool& children, std::size_t i, const Vec3f& position, const Vec3f& velocity,
                       float inverse_mass, const Vec3f& colour, const SpawnAttributes& a, const Draw& draw) {
  children.column(Attribute::px)[i] = position.x();
  children.column(Attribute::py)[i] = position.y();
  children.column(Attribute::pz)[i] = position.z();
  children.column(Attribute::vx)[i] = velocity.x();
  children.column(Attribute::vy)[i] = velocity.y();
  children.column(Attribute::vz)[i] = velocity.z();
  children.column(Attribute::inverse_mass)[i] = inverse_mass;
  if (children.has(Attribute::lifetime)) children.column(Attribute::lifetime)[i] = a.lifetime.at(draw(SpawnDraw::lifetime));
  if (children.has(Attribute::red)) {
    children.column(Attribute::red)[i] = colour.x();
    children.column(Attribute::green)[i] = colour.y();
    children.column(Attribute::blue)[i] = colour.z();
    children.column(Attribute::alpha)[i] = a.alpha;
  }
  if (children.has(Attribute::size)) children.column(Attribute::size)[i] = a.size.at(draw(SpawnDraw::size));
}

}  // namespace plume
