#include "core/colliders/collider_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/random.hpp"

namespace plume {
namespace {

float uniform(std::uint64_t key, std::uint64_t n, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(random_bits(7, key, n) >> 40) / static_cast<float>(1 << 24);
}

Aabb random_box(std::uint64_t key, float reach, float size) {
  const Vec3f lo(uniform(key, 0, -reach, reach), uniform(key, 1, -reach, reach), uniform(key, 2, -reach, reach));
  return {lo, lo + Vec3f(uniform(key, 3, 0, size), uniform(key, 4, 0, size), uniform(key, 5, 0, size))};
}

TEST(ColliderGrid, VisitsExactlyTheOverlappingCollidersOnceEach) {
  std::vector<Aabb> colliders;
  for (std::uint64_t i = 0; i < 300; ++i) colliders.push_back(random_box(i, 50, i % 10 == 0 ? 30.0f : 2.0f));
  colliders.push_back(Aabb::everywhere());
  ColliderGrid grid;
  grid.build(colliders);
  EXPECT_GT(grid.cells(), 1u);
  for (std::uint64_t q = 0; q < 500; ++q) {
    // Short steps and long ones, some beyond the grid.
    const Aabb query = random_box(1000 + q, 70, q % 3 == 0 ? 20.0f : 0.05f);
    std::vector<std::uint32_t> visited, expected;
    grid.visit(query, [&](std::uint32_t i) { visited.push_back(i); });
    for (std::uint32_t i = 0; i < colliders.size(); ++i) {
      if (colliders[i].overlaps(query)) expected.push_back(i);
    }
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, expected) << "query " << q;
  }
}

TEST(ColliderGrid, TightenedPartsDecideStepsWithinACellAndTheWholeBoundsTheRest) {
  // Two slabs over the same ground, the first tightened to nothing above y = 0.2, and three
  // small boxes that make the cells a metre across.
  const std::vector<Aabb> colliders{{{-10, -1, -10}, {10, 1, 10}},
                                    {{-10, -1, -10}, {10, 1, 10}},
                                    {{8, -1, 8}, {9, 0, 9}},
                                    {{-9, -1, 8}, {-8, 0, 9}},
                                    {{8, -1, -9}, {9, 0, -8}}};
  ColliderGrid grid;
  grid.build(colliders);
  grid.tighten([](std::uint32_t i, const Aabb& part) {
    EXPECT_TRUE((part.hi - part.lo).maxCoeff() <= 1.01f) << "a part is within its cell";
    Aabb low = part;
    if (i == 0) low.hi.y() = std::min(part.hi.y(), 0.2f);
    return low;
  });
  const auto visited = [&](const Aabb& query) {
    std::vector<std::uint32_t> v;
    grid.visit(query, [&](std::uint32_t i) { v.push_back(i); });
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(visited({{0.1f, 0.5f, 0.1f}, {0.12f, 0.52f, 0.1f}}), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(visited({{0.1f, 0.1f, 0.1f}, {0.12f, 0.12f, 0.1f}}), (std::vector<std::uint32_t>{0, 1}));
  // A step across the whole grid tests the bounds: both, once each.
  EXPECT_EQ(visited({{-9, 0.5f, -9}, {9, 0.6f, 9}}), (std::vector<std::uint32_t>{0, 1}));
  // The screen passes a step within a cell only where a part reaches it.
  const float x0[] = {0.1f, 0.1f}, y0[] = {0.5f, 5.0f}, z0[] = {0.1f, 0.1f};
  const float x[] = {0.11f, 0.11f}, y[] = {0.49f, 4.9f}, z[] = {0.1f, 0.1f};
  std::uint32_t maybe[] = {1, 1};
  grid.screen(x0, y0, z0, x, y, z, 2, maybe);
  EXPECT_EQ(maybe[0], 1u);
  EXPECT_EQ(maybe[1], 0u);
}

TEST(ColliderGrid, AnEmptyGridVisitsOnlyTheUnbounded) {
  ColliderGrid grid;
  const std::vector<Aabb> containers{Aabb::everywhere()};
  grid.build(containers);
  std::vector<std::uint32_t> visited;
  grid.visit({{0, 0, 0}, {1, 1, 1}}, [&](std::uint32_t i) { visited.push_back(i); });
  EXPECT_EQ(visited, std::vector<std::uint32_t>{0});
}

}  // namespace
}  // namespace plume
