// Cloth and jello generators: spring counts per class, rest lengths and pins, from the
// lattice's combinatorics.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "systems/cloth.hpp"
#include "systems/jello.hpp"

namespace plume {
namespace {

std::array<std::size_t, kSpringClassCount> count_by_class(const SpringMesh& mesh) {
  std::array<std::size_t, kSpringClassCount> counts{};
  for (SpringClass c : mesh.classes) ++counts[static_cast<std::size_t>(c)];
  return counts;
}

TEST(Cloth, HasStretchShearAndBendSpringsOnTheGrid) {
  ClothDescription c;
  c.width = 7;
  c.height = 5;
  c.spacing = 0.1f;
  const SpringMesh mesh = make_cloth(c);
  ASSERT_EQ(mesh.positions.size(), 35u);
  const auto counts = count_by_class(mesh);
  EXPECT_EQ(counts[0], 5u * 6 + 7u * 4);      // along rows and columns
  EXPECT_EQ(counts[1], 2u * 6 * 4);           // both diagonals of every cell
  EXPECT_EQ(counts[2], 5u * 5 + 7u * 3);      // across two cells
  for (std::size_t s = 0; s < mesh.springs.size(); ++s) {
    const float expected = mesh.classes[s] == SpringClass::stretch ? 0.1f
                           : mesh.classes[s] == SpringClass::shear ? 0.1f * std::sqrt(2.0f)
                                                                    : 0.2f;
    EXPECT_NEAR(mesh.springs[s].rest_length, expected, 1e-6f);
  }
}

TEST(Cloth, PinsTheNamedCornersAndIndices) {
  ClothDescription c;
  c.width = 4;
  c.height = 3;
  c.pinned_corners = {ClothCorner::top_right, ClothCorner::bottom_left};
  c.pinned_indices = {5};
  const SpringMesh mesh = make_cloth(c);
  for (std::uint32_t i = 0; i < 12; ++i) {
    const bool pinned = i == 3 || i == 8 || i == 5;
    EXPECT_EQ(mesh.inverse_mass[i] == 0.0f, pinned) << i;
  }
  c.pinned_indices = {12};
  EXPECT_THROW(make_cloth(c), std::invalid_argument);
  c.pinned_indices.clear();
  c.width = 1;
  EXPECT_THROW(make_cloth(c), std::invalid_argument);
}

TEST(Jello, HasStructuralShearAndBendSpringsThroughTheLattice) {
  JelloDescription j;
  j.size = 4;
  const SpringMesh mesh = make_jello(j);
  const std::size_t n = 4;
  ASSERT_EQ(mesh.positions.size(), n * n * n);
  const auto counts = count_by_class(mesh);
  EXPECT_EQ(counts[0], 3 * n * n * (n - 1));
  EXPECT_EQ(counts[1], 6 * n * (n - 1) * (n - 1) + 4 * (n - 1) * (n - 1) * (n - 1));
  EXPECT_EQ(counts[2], 3 * n * n * (n - 2));
  for (const DampedSpring& s : mesh.springs) {
    const float l = (mesh.positions[s.a] - mesh.positions[s.b]).norm();
    EXPECT_FLOAT_EQ(s.rest_length, l) << "built at rest";
  }
}

}  // namespace
}  // namespace plume
