#pragma once
// The part of the force fields that is linear in velocity: drag f = -k v and wind
// f = c (w(t) - v) each contribute -k I (or -c I) to df/dv, the same for every particle.
// The implicit steps take this part implicitly and the rest of the fields explicitly.
#include <span>
#include <variant>

#include "core/forces/force_field.hpp"

namespace plume {

// c in df/dv = -c I, summed over the fields.
inline double velocity_damping(std::span<const ForceField> forces) {
  double c = 0.0;
  for (const ForceField& force : forces) {
    if (const auto* d = std::get_if<Drag>(&force)) c += d->k;
    if (const auto* w = std::get_if<Wind>(&force)) c += w->coefficient;
  }
  return c;
}

}  // namespace plume
