#include "systems/jello.hpp"

#include <array>
#include <stdexcept>

namespace plume {

SpringMesh make_jello(const JelloDescription& j) {
  if (j.size < 2) throw std::invalid_argument("a jello needs at least 2 particles per edge");
  if (!(j.spacing > 0.0f)) throw std::invalid_argument("jello spacing must be positive");
  if (!(j.particle_mass > 0.0f)) throw std::invalid_argument("jello particle mass must be positive");
  const std::int64_t n = j.size;
  SpringMesh mesh;
  for (std::int64_t z = 0; z < n; ++z) {
    for (std::int64_t y = 0; y < n; ++y) {
      for (std::int64_t x = 0; x < n; ++x) {
        mesh.positions.push_back(j.origin + j.spacing * Vec3f(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
      }
    }
  }
  mesh.inverse_mass.assign(mesh.positions.size(), 1.0f / j.particle_mass);

  // Each lattice offset links a particle to one neighbour; taking only offsets that are
  // "positive" (first non-zero component > 0) connects every pair once.
  struct Link {
    std::array<std::int64_t, 3> d;
    SpringClass kind;
  };
  std::vector<Link> links;
  for (std::int64_t dz = -1; dz <= 1; ++dz) {
    for (std::int64_t dy = -1; dy <= 1; ++dy) {
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const std::array<std::int64_t, 3> d{dx, dy, dz};
        const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
        const std::int64_t first = dx != 0 ? dx : dy != 0 ? dy : dz;
        if (nonzero == 0 || first < 0) continue;
        links.push_back({d, nonzero == 1 ? SpringClass::stretch : SpringClass::shear});
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    std::array<std::int64_t, 3> d{0, 0, 0};
    d[axis] = 2;
    links.push_back({d, SpringClass::bend});
  }

  const auto index = [n](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint32_t>((z * n + y) * n + x);
  };
  for (std::int64_t z = 0; z < n; ++z) {
    for (std::int64_t y = 0; y < n; ++y) {
      for (std::int64_t x = 0; x < n; ++x) {
        for (const Link& link : links) {
          const std::int64_t bx = x + link.d[0], by = y + link.d[1], bz = z + link.d[2];
          if (bx < 0 || by < 0 || bz < 0 || bx >= n || by >= n || bz >= n) continue;
          const SpringParameters& p = link.kind == SpringClass::stretch ? j.structural
                                      : link.kind == SpringClass::shear ? j.shear
                                                                         : j.bend;
          mesh.connect(index(x, y, z), index(bx, by, bz), link.kind, p);
        }
      }
    }
  }
  return mesh;
}

}  // namespace plume
