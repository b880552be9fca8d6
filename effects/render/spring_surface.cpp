#include "effects/render/spring_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plume {

std::vector<std::uint32_t> surface_triangles(std::span<const std::uint32_t> springs, std::span<const float> x,
                                             std::span<const float> y, std::span<const float> z) {
  const std::size_t n = std::min({x.size(), y.size(), z.size()});
  const auto distance = [&](std::uint32_t a, std::uint32_t b) {
    return std::hypot(x[a] - x[b], y[a] - y[b], z[a] - z[b]);
  };
  // Each particle's neighbours, sorted: the springs as an adjacency list (CSR).
  std::vector<std::uint32_t> degree(n + 1, 0);
  float shortest = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k + 1 < springs.size(); k += 2) {
    const std::uint32_t a = springs[k], b = springs[k + 1];
    if (a >= n || b >= n || a == b) continue;
    ++degree[a + 1];
    ++degree[b + 1];
    shortest = std::min(shortest, distance(a, b));
  }
  std::vector<std::uint32_t> triangles;
  if (!(shortest > 0.0f) || !std::isfinite(shortest)) return triangles;
  for (std::size_t i = 0; i < n; ++i) degree[i + 1] += degree[i];
  std::vector<std::uint32_t> neighbours(degree[n]);
  std::vector<std::uint32_t> filled(degree.begin(), degree.end() - 1);
  for (std::size_t k = 0; k + 1 < springs.size(); k += 2) {
    const std::uint32_t a = springs[k], b = springs[k + 1];
    if (a >= n || b >= n || a == b) continue;
    neighbours[filled[a]++] = b;
    neighbours[filled[b]++] = a;
  }
  for (std::size_t i = 0; i < n; ++i) std::sort(neighbours.begin() + degree[i], neighbours.begin() + degree[i + 1]);
  const auto joined = [&](std::uint32_t a, std::uint32_t b) {
    return std::binary_search(neighbours.begin() + degree[a], neighbours.begin() + degree[a + 1], b);
  };

  // Every triangle once: a < b < c, found from its side (a, b).
  const float longest = kSurfaceSideRatio * shortest;
  for (std::uint32_t a = 0; a < n; ++a) {
    for (std::uint32_t j = degree[a]; j < degree[a + 1]; ++j) {
      const std::uint32_t b = neighbours[j];
      if (b <= a || distance(a, b) > longest) continue;
      for (std::uint32_t k = j + 1; k < degree[a + 1]; ++k) {
        const std::uint32_t c = neighbours[k];
        if (distance(a, c) > longest || distance(b, c) > longest || !joined(b, c)) continue;
        triangles.insert(triangles.end(), {a, b, c});
      }
    }
  }
  return triangles;
}

}  // namespace plume
