#pragma once
// The per-particle forces: each depends only on one particle's own state (and time), so a
// chunk of particles can evaluate all of them in cache without seeing any other chunk.
// Dispatch happens once per block, never per particle: the inner loops are the kernels'.
// Kernels take the block by value: pointers held in a local copy cannot be changed by the
// kernel's own stores, so together with restrict the loops vectorise.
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

inline void accumulate(const ForceField& force, const ParticleBlock& block, double t) {
  std::visit([&](const auto& f) { f.accumulate(block, t); }, force);
}

}  // namespace plume
