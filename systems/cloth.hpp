#pragma once
// A rectangular cloth of W x H particles: stretch springs along rows and columns, shear
// springs on both diagonals of every cell, bend springs across two cells. The cloth hangs in
// the plane spanned by `across` (columns) and `down` (rows) from `origin`, the top-left
// particle; row 0 is the top edge.
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "systems/spring_mesh.hpp"

namespace plume {

enum class ClothCorner : std::uint8_t { top_left, top_right, bottom_left, bottom_right };

struct ClothDescription {
  std::uint32_t width = 32;   // particles per row, >= 2
  std::uint32_t height = 32;  // rows, >= 2
  float spacing = 0.05f;      // metres between neighbours
  float particle_mass = 0.001f;
  Vec3f origin{0.0f, 2.0f, 0.0f};
  Vec3f across{1.0f, 0.0f, 0.0f};  // unit
  Vec3f down{0.0f, -1.0f, 0.0f};   // unit, perpendicular to across
  SpringParameters stretch{10000.0f, 1.0f};
  SpringParameters shear{1000.0f, 0.5f};
  SpringParameters bend{100.0f, 0.1f};
  std::vector<ClothCorner> pinned_corners{ClothCorner::top_left, ClothCorner::top_right};
  std::vector<std::uint32_t> pinned_indices;  // row * width + column
};

// Particle index of a corner.
std::uint32_t corner_index(const ClothDescription& cloth, ClothCorner corner);

// Throws std::invalid_argument for a grid under 2 x 2, a non-positive spacing or mass, or a
// pinned index outside the grid.
SpringMesh make_cloth(const ClothDescription& cloth);

}  // namespace plume
