#pragma once
// An impact of a particle on a collider in a World's step, for the host to read after
// advance() or step() (World::collisions): a sound, a decal, a splash of the game's own.
//
// An impact is a contact in which the particle heads into the surface, N . V < 0 with V its
// velocity relative to the surface's (a moving collider's v + w x r), and was not resting on
// it already, or any touch of a drain ("kill"); speed is |N . V| at the step's end, before
// the response. Planes report theirs too (plane = true). Each step keeps at most the scene's
// "collision_events": {"budget": N} of them, in slot, layer and particle order, at any
// thread count; the rest are counted in World::collisions_dropped().
#include <cstdint>

#include <plume/collider_handle.hpp>
#include <plume/effect_handle.hpp>
#include <plume/float3.hpp>

namespace plume {

struct CollisionEvent {
  EffectHandle effect;      // whose particle hit
  ColliderHandle collider;  // the scene collider it hit; null for an effect's own, or a plane
  std::uint32_t layer = 0;  // the effect's layer (ParticleView::layer_name)
  std::uint32_t shape = 0;  // the collider's index in that layer's colliders (the scene's first),
                            // or with `plane` the plane's in its planes (the scene's first)
  bool plane = false;       // it hit a plane, not a collider
  double time = 0.0;        // the World's time at the end of the step
  Float3 position{};        // the contact point on the surface, m
  Float3 normal{};          // the surface's unit normal there, towards the particle
  float speed = 0.0f;       // the normal speed of impact |N . V|, m/s
  std::uint64_t particle = 0;  // the particle's spawn serial within its layer
};

}  // namespace plume
