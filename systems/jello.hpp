#pragma once
// A jello cube: an n x n x n lattice of particles with structural springs between axis
// neighbours (SpringClass::stretch), shear springs along the diagonals of every face and
// through every cell, and bend springs two cells apart along each axis.
#include <cstdint>

#include "core/vec3.hpp"
#include "systems/spring_mesh.hpp"

namespace plume {

struct JelloDescription {
  std::uint32_t size = 8;      // particles per edge, >= 2
  float spacing = 0.1f;        // metres
  float particle_mass = 0.01f;
  Vec3f origin{0.0f, 1.0f, 0.0f};  // the corner with the smallest coordinates
  SpringParameters structural{2000.0f, 2.0f};
  SpringParameters shear{1000.0f, 1.0f};
  SpringParameters bend{200.0f, 0.5f};
};

// Throws std::invalid_argument for an edge under 2 particles or a non-positive spacing or mass.
SpringMesh make_jello(const JelloDescription& jello);

}  // namespace plume
