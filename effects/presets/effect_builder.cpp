#include "effects/presets/effect_builder.hpp"

#include <string_view>

#include "core/random.hpp"

namespace plume {
namespace {

// FNV-1a of a name: folds the effect's name into its random keys.
std::uint64_t name_key(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

}  // namespace

// Streams 0 and 1 of a name key the effect as built; 2 + n its n-th trigger.
std::uint64_t trigger_seed(std::uint64_t scene_seed, std::string_view name, std::uint64_t n) {
  return random_bits(scene_seed, name_key(name), 2 + n);
}

GravitySources gravity_sources(const EffectSpec& d, std::span<const ForceField> shared_forces) {
  struct OwnGravity {
    GravitySources operator()(const ParticlesEffect& e) const { return {0, gravity_count(e.forces), false}; }
    GravitySources operator()(const ClothEffect& e) const { return preset(e.parameters.gravity); }
    GravitySources operator()(const JelloEffect& e) const { return preset(e.parameters.gravity); }
    GravitySources operator()(const FluidEffect& e) const { return preset(e.parameters.gravity); }
    GravitySources operator()(const EmitterEffect& e) const { return preset(e.parameters.gravity); }
    GravitySources operator()(const FireworksEffect& e) const { return preset(e.parameters.gravity); }
    // A zero gravity is none: the presets add no field for it.
    static GravitySources preset(const Vec3f& g) { return {0, g != Vec3f::Zero() ? 1u : 0u, true}; }
  };
  GravitySources sources = std::visit(OwnGravity{}, d.kind);
  sources.scene = gravity_count(shared_forces);
  return sources;
}

Effect build_effect(const EffectSpec& d, const SceneContext& scene) {
  const std::uint64_t seed = random_bits(scene.seed, name_key(d.name), 0);
  const BlueprintContext context{scene.forces, scene.planes, scene.dt,
                                 static_cast<std::uint32_t>(random_bits(scene.seed, name_key(d.name), 1)),
                                 scene.colliders};
  struct Builder {
    const EffectSpec& d;
    const SceneContext& scene;
    const BlueprintContext& context;
    std::uint64_t seed;

    Effect operator()(const ParticlesEffect& e) const {
      return Effect(d.name, d.type, d.placement, build_system(e, scene.forces, scene.planes, scene.colliders));
    }
    Effect operator()(const ClothEffect& e) const {
      return Effect(d.name, d.type, d.placement,
                    build_cloth_system(e, d.placement, scene.forces, scene.planes, scene.colliders));
    }
    Effect operator()(const JelloEffect& e) const {
      return Effect(d.name, d.type, d.placement,
                    build_jello_system(e, d.placement, scene.forces, scene.planes, scene.colliders));
    }
    Effect operator()(const FluidEffect& e) const {
      return Effect(d.name, d.type, d.placement, build_fluid_system(e, scene.forces, scene.planes));
    }
    Effect operator()(const EmitterEffect& e) const {
      std::vector<LayerBlueprint> layers;
      layers.push_back(emitter_effect_layer(d.type, e.parameters, context));
      if (e.parameters.on_collision) add_on_collision(layers, 0, *e.parameters.on_collision, e.parameters.gravity, context);
      return Effect(d.name, d.type, e.parameters.blend, d.placement, std::move(layers), seed);
    }
    Effect operator()(const FireworksEffect& e) const {
      return Effect(d.name, d.type, e.parameters.blend, d.placement, fireworks_layers(e.parameters, context), seed);
    }
  };
  return std::visit(Builder{d, scene, context, seed}, d.kind);
}

}  // namespace plume
