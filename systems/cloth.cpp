#include "systems/cloth.hpp"

#include <stdexcept>
#include <string>

namespace plume {

std::uint32_t corner_index(const ClothDescription& c, ClothCorner corner) {
  switch (corner) {
    case ClothCorner::top_left: return 0;
    case ClothCorner::top_right: return c.width - 1;
    case ClothCorner::bottom_left: return (c.height - 1) * c.width;
    case ClothCorner::bottom_right: return c.height * c.width - 1;
  }
  return 0;
}

SpringMesh make_cloth(const ClothDescription& c) {
  if (c.width < 2 || c.height < 2) throw std::invalid_argument("a cloth needs at least 2 x 2 particles");
  if (!(c.spacing > 0.0f)) throw std::invalid_argument("cloth spacing must be positive");
  if (!(c.particle_mass > 0.0f)) throw std::invalid_argument("cloth particle mass must be positive");
  const std::uint32_t w = c.width, h = c.height;
  SpringMesh mesh;
  mesh.positions.reserve(std::size_t{w} * h);
  for (std::uint32_t r = 0; r < h; ++r) {
    for (std::uint32_t col = 0; col < w; ++col) {
      mesh.positions.push_back(c.origin + c.spacing * (static_cast<float>(col) * c.across + static_cast<float>(r) * c.down));
    }
  }
  mesh.inverse_mass.assign(mesh.positions.size(), 1.0f / c.particle_mass);
  for (ClothCorner corner : c.pinned_corners) mesh.inverse_mass[corner_index(c, corner)] = 0.0f;
  for (std::uint32_t i : c.pinned_indices) {
    if (i >= mesh.positions.size()) {
      throw std::invalid_argument("pinned particle " + std::to_string(i) + " is outside the " + std::to_string(w) +
                                  " x " + std::to_string(h) + " cloth");
    }
    mesh.inverse_mass[i] = 0.0f;
  }

  const auto at = [w](std::uint32_t r, std::uint32_t col) { return r * w + col; };
  for (std::uint32_t r = 0; r < h; ++r) {
    for (std::uint32_t col = 0; col < w; ++col) {
      if (col + 1 < w) mesh.connect(at(r, col), at(r, col + 1), SpringClass::stretch, c.stretch);
      if (r + 1 < h) mesh.connect(at(r, col), at(r + 1, col), SpringClass::stretch, c.stretch);
      if (col + 1 < w && r + 1 < h) {
        mesh.connect(at(r, col), at(r + 1, col + 1), SpringClass::shear, c.shear);
        mesh.connect(at(r, col + 1), at(r + 1, col), SpringClass::shear, c.shear);
      }
      if (col + 2 < w) mesh.connect(at(r, col), at(r, col + 2), SpringClass::bend, c.bend);
      if (r + 2 < h) mesh.connect(at(r, col), at(r + 2, col), SpringClass::bend, c.bend);
    }
  }
  return mesh;
}

}  // namespace plume
