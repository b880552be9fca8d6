#pragma once
// The per-particle forces: each depends only on one particle's own state (and time), so a
// chunk of particles can evaluate all of them in cache without seeing any other chunk.
// Dispatch happens once per block, never per particle: the inner loops are the kernels'.
// Kernels take the block by value: pointers held in a local copy cannot be changed by the
// kernel's own stores, so together with restrict the loops vectorise.
// A field evaluated every few steps (CurlNoise::every) is told the system's step number too.
#include <cstdint>
#include <variant>

#include "core/forces/attractor.hpp"
#include "core/forces/buoyancy.hpp"
#include "core/forces/curl_noise.hpp"
#include "core/forces/drag.hpp"
#include "core/forces/gravity.hpp"
#include "core/forces/vortex.hpp"
#include "core/forces/wind.hpp"

namespace plume {

using ForceField = std::variant<Gravity, Drag, Wind, Vortex, Attractor, Buoyancy, CurlNoise>;

// Field `force`'s forces on `block` at time t, in the system's step number `step`.
inline void accumulate(const ForceField& force, const ParticleBlock& block, double t, std::uint64_t step) {
  std::visit(
      [&](const auto& f) {
        if constexpr (requires { f.accumulate(block, t, step); }) {
          f.accumulate(block, t, step);
        } else {
          f.accumulate(block, t);
        }
      },
      force);
}

}  // namespace plume
