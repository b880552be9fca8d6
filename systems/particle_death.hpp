#pragma once
// Where and how fast a particle was going when it died: what a sub-emitter needs to burst
// children from it after the step.
#include <cstdint>

namespace plume {

struct ParticleDeath {
  float x, y, z;
  float vx, vy, vz;
  std::uint64_t serial;
};

}  // namespace plume
