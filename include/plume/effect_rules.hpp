#pragma once
// How a World treats one effect: what it does with it when it matters little (off-screen or
// far from the camera the host set), how large a sphere about its emitter holds it, and
// the caps on its particles and on its triggered instances.
#include <cstddef>
#include <string>
#include <string_view>

namespace plume {

enum class CullPolicy {
  never,       // always stepped: effects that must stay in sync, such as fireworks on a show's beat
  pause,       // not stepped while culled; resumes where it stopped (its clock stops too)
  lower_rate,  // stepped every WorldOptions::culled_step_ratio steps, with that many times dt
};

struct EffectRules {
  std::string effect{};  // a scene effect's name, or an effect type ("fire"); a name wins over a type
  CullPolicy cull = CullPolicy::pause;
  float radius = 10.0f;             // m, >= 0: the sphere about the emitter tested against the view
  float max_distance = 1000.0f;     // m, > 0: farther from the eye than this counts as culled
  std::size_t max_particles = 0;    // live particles at once over the effect's pools; 0: as sized
  std::size_t max_instances = 8;    // triggered instances alive at once, in [1, kMaxInstances]
};

inline constexpr std::size_t kMaxInstances = 4096;

// The rules an effect of this type gets when the host names none: fireworks and the fixed
// sets (particles, cloth, jello) are never culled; smoke, fire and snow pause.
EffectRules default_rules(std::string_view type);

}  // namespace plume
