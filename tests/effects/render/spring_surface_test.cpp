#include "effects/render/spring_surface.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace plume {
namespace {

// An n x n cloth of 1 m cells in the xy plane with the cloth's three kinds of springs.
struct Cloth {
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> springs;
};

Cloth cloth(int n, bool shear, bool bend) {
  Cloth c;
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * n + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      c.x.push_back(static_cast<float>(i));
      c.y.push_back(static_cast<float>(j));
      c.z.push_back(0.0f);
    }
  }
  const auto join = [&](int i, int j, int k, int l) {
    if (k < n && l < n && k >= 0) c.springs.insert(c.springs.end(), {at(i, j), at(k, l)});
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      join(i, j, i + 1, j);
      join(i, j, i, j + 1);
      if (shear) {
        join(i, j, i + 1, j + 1);
        join(i, j, i - 1, j + 1);
      }
      if (bend) {
        join(i, j, i + 2, j);
        join(i, j, i, j + 2);
      }
    }
  }
  return c;
}

TEST(SpringSurface, EveryClothCellGivesTheFourTrianglesOfItsTwoDiagonals) {
  const Cloth c = cloth(4, true, true);
  const std::vector<std::uint32_t> triangles = surface_triangles(c.springs, c.x, c.y, c.z);
  ASSERT_EQ(triangles.size(), 3u * 4u * 9u) << "3 x 3 cells, none across two cells";
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const std::uint32_t a = triangles[t], b = triangles[t + 1], c2 = triangles[t + 2];
    EXPECT_LT(a, b);
    EXPECT_LT(b, c2);
    // Corners within one cell: no side longer than its diagonal.
    for (const auto& [p, q] : {std::pair{a, b}, std::pair{a, c2}, std::pair{b, c2}}) {
      EXPECT_LE(std::abs(c.x[p] - c.x[q]), 1.0f);
      EXPECT_LE(std::abs(c.y[p] - c.y[q]), 1.0f);
    }
  }
}

TEST(SpringSurface, SpringsThatCloseNoTriangleHaveNoSurface) {
  const Cloth grid = cloth(4, false, true);  // rows and columns only: squares, no triangles
  EXPECT_TRUE(surface_triangles(grid.springs, grid.x, grid.y, grid.z).empty());
  const std::vector<float> x{0, 1, 2}, y{0, 0, 0}, z{0, 0, 0};
  const std::vector<std::uint32_t> chain{0, 1, 1, 2, 0, 5};  // a spring past the particles is ignored
  EXPECT_TRUE(surface_triangles(chain, x, y, z).empty());
}

}  // namespace
}  // namespace plume
