// The level-set lattice on its own, filled with analytic distances (no file): its march
// against the analytic sphere's root, and its frame when moved and turned.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/colliders/collider.hpp"

namespace plume {
namespace {

constexpr float kVoxel = 0.05f;
constexpr float kBand = 3.0f * kVoxel;

// phi(x) clamped to the band, sampled over `lower` + voxel (i, j, k) as a level set's band is.
template <class Distance>
std::shared_ptr<const LevelSetLattice> sampled(const Vec3f& lower, const Vec3f& upper, Distance phi) {
  auto l = std::make_shared<LevelSetLattice>();
  l->lower = lower;
  l->voxel = kVoxel;
  for (int a = 0; a < 3; ++a) l->counts[a] = static_cast<std::size_t>(std::ceil((upper[a] - lower[a]) / kVoxel)) + 1;
  for (std::size_t k = 0; k < l->counts[2]; ++k) {
    for (std::size_t j = 0; j < l->counts[1]; ++j) {
      for (std::size_t i = 0; i < l->counts[0]; ++i) {
        const Vec3f x = lower + kVoxel * Vec3f(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
        l->samples.push_back(std::clamp(phi(x), -kBand, kBand));
      }
    }
  }
  return l;
}

TEST(LevelSet, TheMarchMeetsASphereWhereTheAnalyticRootIs) {
  const SolidSphere exact{{0.0f, 0.0f, 0.0f}, 1.0f};
  const LevelSet sdf = LevelSet::at_rest(
      sampled(Vec3f::Constant(-1.3f), Vec3f::Constant(1.3f), [](const Vec3f& x) { return x.norm() - 1.0f; }));
  std::mt19937 random(5);
  std::normal_distribution<float> normal;
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const Vec3f from = 2.0f * Vec3f(normal(random), normal(random), normal(random)).normalized();
    const Vec3f to = 0.8f * Vec3f(normal(random), normal(random), normal(random));
    const Vec3f s = to - from;
    const float want = segment_entry(exact, from, s), got = segment_entry(sdf, from, s);
    if (want == kNoHit) {
      // Missing the sphere, the march may only graze the trilinear surface within a voxel.
      if (got != kNoHit) {
        EXPECT_LT(std::abs(surface_distance(exact, from + got * s).distance), kVoxel);
      }
      continue;
    }
    ++hits;
    ASSERT_NE(got, kNoHit) << k;
    EXPECT_NEAR(got * s.norm(), want * s.norm(), 0.5f * kVoxel) << k;
  }
  EXPECT_GT(hits, 100);
}

TEST(LevelSet, MovedAndTurnedItCarriesItsSurfaceAndNormals) {
  // A slab 0.2 m thick with y its normal, turned a quarter about z and moved to (3, 0, 0):
  // a wall at x = 3 +- 0.1 facing along x.
  const auto slab = [](const Vec3f& x) {
    const Vec3f q = x.cwiseAbs() - Vec3f(0.5f, 0.1f, 0.5f);
    return q.cwiseMax(0.0f).norm() + std::min(q.maxCoeff(), 0.0f);
  };
  Collider wall;
  wall.shape = LevelSet::at_rest(sampled(Vec3f::Constant(-0.7f), Vec3f::Constant(0.7f), slab));
  move_shape(wall.shape, {3.0f, 0.0f, 0.0f}, Eigen::AngleAxisf(0.5f * static_cast<float>(M_PI), Vec3f::UnitZ()).toRotationMatrix());
  EXPECT_NEAR(centre(wall.shape).x(), 3.0f, 1e-6f);
  const SurfaceDistance right = surface_distance(wall, {3.2f, 0.05f, 0.1f});
  EXPECT_NEAR(right.distance, 0.1f, 0.5f * kVoxel);
  EXPECT_NEAR(right.normal.x(), 1.0f, 1e-3f);
  const Aabb box = bounds(wall);
  EXPECT_LT(box.lo.x(), 2.9f);
  EXPECT_GT(box.hi.y(), 0.5f);
  // A step from the left at 100 m/s stops on the wall's left face.
  const float t = segment_entry(wall, {2.0f, 0.1f, 0.0f}, {100.0f / 240.0f * 4.0f, 0.0f, 0.0f});
  ASSERT_NE(t, kNoHit);
  EXPECT_NEAR(2.0f + t * 100.0f / 60.0f, 2.9f, 0.5f * kVoxel);
}

}  // namespace
}  // namespace plume
