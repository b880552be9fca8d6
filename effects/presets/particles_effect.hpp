#pragma once
// The "particles" effect: a fixed set of particles, given one by one or generated from a
// layout, under the scene's forces and planes and its own:
//   {"type": "particles", "name": "rain", "generate": {"layout": "w1", "count": 10000}}
//   {"type": "particles", "name": "pair",
//    "particles": [{"x": [0, 1, 0], "v": [0, 0, 0], "mass": 1}, {"x": [1, 1, 0], "mass": 0}],
//    "springs": [{"a": 0, "b": 1, "rest": 1.0, "ks": 100, "kd": 1}]}
// Defaults: x and v [0, 0, 0], mass 1 (0 pins a particle), layout "w1", count 10000,
// rest the particles' initial distance, ks 1, kd 0, no forces, planes or "colliders" of its own.
#include <cstddef>
#include <span>
#include <variant>
#include <vector>

#include "core/colliders/collider.hpp"
#include "core/forces/damped_spring.hpp"
#include "core/forces/force_field.hpp"
#include "core/forces/interaction_force.hpp"
#include "core/plane_collider.hpp"
#include "core/vec3.hpp"
#include "effects/scene/json_reader.hpp"
#include "systems/particle_system.hpp"

namespace plume {

struct InitialParticle {
  Vec3f position{0.0f, 0.0f, 0.0f};
  Vec3f velocity{0.0f, 0.0f, 0.0f};
  float inverse_mass = 1.0f;  // 0 pins the particle
};

enum class ParticleLayout { w1 };  // the W1 rain block (emitters/rain_block.hpp)

struct GeneratedParticles {
  ParticleLayout layout = ParticleLayout::w1;
  std::size_t count = 10000;
};

struct ParticlesEffect {
  std::variant<std::vector<InitialParticle>, GeneratedParticles> particles;
  // Springs join given particles by index; their rest lengths are resolved on reading.
  std::vector<DampedSpring> springs;
  std::vector<ForceField> forces;
  std::vector<InteractionForce> interactions;  // separation, flocking: between its own particles
  std::vector<Plane> planes;
  std::vector<Collider> colliders;
};

[[nodiscard]] std::size_t particle_count(const ParticlesEffect& effect);

// Reads a "particles" entry of the scene's "effects".
ParticlesEffect parse_particles_effect(const JsonObject& effect);

// The effect's particle system, spawned and ready to step. The scene's shared forces,
// planes and colliders act before the effect's own.
ParticleSystem build_system(const ParticlesEffect& effect, std::span<const ForceField> shared_forces,
                            std::span<const Plane> shared_planes, std::span<const Collider> shared_colliders = {});

}  // namespace plume
