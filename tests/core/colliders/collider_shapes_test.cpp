#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/colliders/collider.hpp"
#include "tests/core/colliders/height_field_grid.hpp"

namespace plume {
namespace {

TEST(ColliderShapes, SphereDistanceAndEntryAreExact) {
  const SolidSphere sphere{{1, 2, 3}, 2.0f};
  const SurfaceDistance d = surface_distance(sphere, {1, 2, 8});
  EXPECT_FLOAT_EQ(d.distance, 3.0f);
  EXPECT_TRUE(d.normal.isApprox(Vec3f(0, 0, 1)));
  // From 10 m above the top heading down 20 m: enters at y = 4, a fraction 6/20 in.
  EXPECT_FLOAT_EQ(segment_entry(sphere, {1, 12, 3}, {0, -20, 0}), 0.4f);
  // Passing beside it, and stopping short of it: no entry.
  EXPECT_EQ(segment_entry(sphere, {4, 12, 3}, {0, -20, 0}), kNoHit);
  EXPECT_EQ(segment_entry(sphere, {1, 12, 3}, {0, -5, 0}), kNoHit);
}

TEST(ColliderShapes, RotatedBoxDistanceNormalAndSlabEntry) {
  SolidBox box;
  box.centre = {0, 1, 0};
  box.half_extents = {2, 0.5f, 1};
  box.rotation = Eigen::AngleAxisf(static_cast<float>(M_PI / 2), Vec3f::UnitZ()).toRotationMatrix();
  // Turned a quarter about z, the box's long x axis stands along y: its top is y = 3.
  const SurfaceDistance top = surface_distance(box, {0, 4, 0});
  EXPECT_NEAR(top.distance, 1.0f, 1e-6);
  EXPECT_NEAR(top.normal.y(), 1.0f, 1e-6);
  // Inside, the nearest face wins: 0.1 m from the x = 0.5 side.
  const SurfaceDistance in = surface_distance(box, {0.4f, 1, 0});
  EXPECT_NEAR(in.distance, -0.1f, 1e-6);
  EXPECT_NEAR(in.normal.x(), 1.0f, 1e-6);
  // Beyond a corner the distance is to the corner.
  EXPECT_NEAR(surface_distance(box, {3.5f, 1, 5}).distance, std::hypot(3.0f, 4.0f), 1e-5);
  EXPECT_NEAR(segment_entry(box, {5, 1, 0}, {-10, 0, 0}), 0.45f, 1e-6);
  EXPECT_EQ(segment_entry(box, {5, 1, 2}, {-10, 0, 0}), kNoHit);
  const Aabb b = bounds(box);
  EXPECT_NEAR(b.hi.y(), 3.0f, 1e-6);
  EXPECT_NEAR(b.hi.x(), 0.5f, 1e-6);
}

TEST(ColliderShapes, CapsuleEntersThroughItsSideAndItsEnds) {
  const SolidCapsule capsule{{0, 0, 0}, {0, 4, 0}, 1.0f};
  EXPECT_FLOAT_EQ(surface_distance(capsule, {3, 2, 0}).distance, 2.0f);
  EXPECT_FLOAT_EQ(surface_distance(capsule, {0, 7, 0}).distance, 2.0f);
  // Side: from x = 5 towards the axis, entering at x = 1.
  EXPECT_FLOAT_EQ(segment_entry(capsule, {5, 2, 0}, {-8, 0, 0}), 0.5f);
  // Cap: straight down onto the top, entering at y = 5.
  EXPECT_FLOAT_EQ(segment_entry(capsule, {0, 9, 0}, {0, -8, 0}), 0.5f);
  // A slanted miss past the cap.
  EXPECT_EQ(segment_entry(capsule, {2, 9, 0}, {0, -2, 0}), kNoHit);
}

TEST(ColliderShapes, HeightFieldIsBilinearWithItsGradientForTheNormal) {
  // A ramp along x: grey 0 at x = 0 to 1 at x = 4, height 2: y = x / 2.
  HeightField field;
  field.size_x = 4;
  field.size_z = 4;
  field.height = 2;
  field.columns = 3;
  field.rows = 2;
  field.grey = std::make_shared<const std::vector<float>>(std::vector<float>{0, 0.5f, 1, 0, 0.5f, 1});
  const SurfaceDistance d = surface_distance(field, {3, 2.5f, 1});
  const Vec3f n = Vec3f(-0.5f, 1, 0).normalized();
  EXPECT_NEAR(d.distance, 1.0f * n.y(), 1e-6);
  EXPECT_TRUE(d.normal.isApprox(n));
  // Falling from y = 5 at x = 2 onto y = 1: a fraction 4/5 of a 5 m drop.
  EXPECT_NEAR(segment_entry(field, {2, 5, 1}, {0, -5, 0}), 0.8f, 1e-5);
  // Off the rectangle there is nothing to hit.
  EXPECT_EQ(segment_entry(field, {5, 5, 1}, {0, -10, 0}), kNoHit);
  // A step that is not a number, or runs off to infinity, meets nothing and ends.
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(segment_entry(field, {2, 5, 1}, {nan, -10, 0}), kNoHit);
  EXPECT_EQ(segment_entry(field, {2, 5, 1}, {0, nan, 0}), kNoHit);
  EXPECT_EQ(segment_entry(field, {nan, 5, 1}, {0, -10, 0}), kNoHit);
  EXPECT_EQ(segment_entry(field, {2, 5, 1}, {inf, 0, inf}), kNoHit);
}

// Under the bilinear surface at p, by the definition: y < origin.y + height * g(x, z).
bool under(const HeightField& f, const Vec3f& p) {
  const float u = (p.x() - f.origin.x()) / f.size_x * static_cast<float>(f.columns - 1);
  const float v = (p.z() - f.origin.z()) / f.size_z * static_cast<float>(f.rows - 1);
  if (u < 0 || v < 0 || u > static_cast<float>(f.columns - 1) || v > static_cast<float>(f.rows - 1)) return false;
  const auto i = std::min(static_cast<std::size_t>(u), f.columns - 2), j = std::min(static_cast<std::size_t>(v), f.rows - 2);
  const float fu = u - static_cast<float>(i), fv = v - static_cast<float>(j);
  const auto g = [&](std::size_t a, std::size_t b) { return (*f.grey)[b * f.columns + a]; };
  const float grey = (g(i, j) * (1 - fu) + g(i + 1, j) * fu) * (1 - fv) + (g(i, j + 1) * (1 - fu) + g(i + 1, j + 1) * fu) * fv;
  return p.y() < f.origin.y() + f.height * grey;
}

TEST(ColliderShapes, HeightFieldEntryCatchesADipBetweenSamples) {
  // One saddle cell, g = fu + fv - 2 fu fv: along the diagonal the surface is a ridge,
  // 2t - 2t^2, so a level step across it goes under and comes out again inside the cell,
  // with both ends above the surface.
  HeightField field;
  field.size_x = field.size_z = 1;
  field.height = 1;
  field.grey = std::make_shared<const std::vector<float>>(std::vector<float>{0, 1, 1, 0});
  const Vec3f p0(0, 0.45f, 0), s(1, 0, 1);  // under where 2t^2 - 2t + 0.45 < 0
  ASSERT_FALSE(under(field, p0));
  ASSERT_FALSE(under(field, p0 + s));
  EXPECT_NEAR(segment_entry(field, p0, s), (2 - std::sqrt(0.4f)) / 4, 1e-6);
}

TEST(ColliderShapes, HeightFieldEntryAcrossManyCellsIsWhereDenseSamplingFindsIt) {
  // Rolling terrain, 33 x 33 samples over 8 m: long slanted steps cross a dozen cells.
  const HeightField field = test::square_height_field({-4, 1, -4}, 8, 0.6f, 33, [](std::size_t i, std::size_t j) {
    return 0.5f + 0.25f * std::sin(0.7f * static_cast<float>(i)) * std::cos(0.5f * static_cast<float>(j));
  });
  int hits = 0;
  for (int k = 0; k < 200; ++k) {
    const float a = 0.1f * static_cast<float>(k);
    const Vec3f p0(-5 + 0.03f * static_cast<float>(k), 2.2f, 3.5f * std::sin(a));
    const Vec3f s(6 * std::cos(a), -1.1f - 0.002f * static_cast<float>(k), -3 * std::sin(1.3f * a));
    // The first of 200,000 samples along the step that is under the surface.
    constexpr int kSamples = 200'000;
    float sampled = kNoHit;
    for (int m = 0; m <= kSamples; ++m) {
      const float t = static_cast<float>(m) / kSamples;
      if (under(field, p0 + t * s)) {
        sampled = t;
        break;
      }
    }
    const float entry = segment_entry(field, p0, s);
    if (sampled == kNoHit) {
      EXPECT_EQ(entry, kNoHit) << "step " << k;
      continue;
    }
    ++hits;
    EXPECT_NEAR(entry, sampled, 1e-4) << "step " << k;
  }
  EXPECT_GT(hits, 50);
}

TEST(ColliderShapes, AHeightFieldsPartOfARegionHoldsAllOfItThatAStepCanMeet) {
  // Hills with rough ground on them (slopes up to 2 in 1), 65 x 65 samples over 16 m, cut
  // into boxes of broad-phase cells of 1.3 m: every point of a box that lies in the solid
  // (down to a metre under the surface, as bounds() allows) or within epsilon of the surface
  // lies in its part.
  const HeightField field = test::square_height_field({-8, 0, -8}, 16, 2.0f, 65, [](std::size_t i, std::size_t j) {
    const float u = static_cast<float>(i), v = static_cast<float>(j);
    return 0.5f + 0.35f * std::sin(0.2f * u) * std::cos(0.15f * v) + 0.1f * std::sin(1.3f * u) * std::cos(1.7f * v);
  });
  constexpr float kReach = 0.05f;
  const Aabb whole = bounds(field);
  int tighter = 0, met = 0;
  for (int bx = 0; bx < 13; ++bx) {
    for (int bz = 0; bz < 13; ++bz) {
      const Vec3f lo(-8.2f + 1.3f * static_cast<float>(bx), whole.lo.y(), -8.2f + 1.3f * static_cast<float>(bz));
      const Aabb region{lo, Vec3f(lo.x() + 1.3f, whole.hi.y() + kReach, lo.z() + 1.3f)};
      const Aabb part = bounds_within(field, kReach, region);
      tighter += part.hi.y() < region.hi.y() - 0.1f;
      for (int k = 0; k < 4000; ++k) {
        // Spread over the box, never on its far faces (lo + 1 (hi - lo) may round past hi).
        const auto at = [&](int axis) {
          const std::uint64_t stride = axis == 0 ? 7919 : axis == 1 ? 104729 : 1299709;
          const float f = static_cast<float>(static_cast<std::uint64_t>(k) * stride % 4000) / 4000.0f;
          return region.lo[axis] + f * (region.hi[axis] - region.lo[axis]);
        };
        const Vec3f p(at(0), at(1), at(2));
        const SurfaceDistance d = surface_distance(field, p);
        const float surface = p.y() - d.distance / d.normal.y();
        if (!(d.distance < kReach) || p.y() < surface - 1.0f) continue;
        ++met;
        EXPECT_TRUE((part.lo.array() <= p.array()).all() && (p.array() <= part.hi.array()).all())
            << "box " << bx << ", " << bz << " point " << p.transpose();
      }
    }
  }
  EXPECT_GT(met, 100'000);
  EXPECT_GT(tighter, 40);  // the parts under the valleys are lower than the whole field's bounds
}

TEST(ColliderShapes, AContainerSeesTheShapeFromInside) {
  Collider c;
  c.shape = SolidSphere{{0, 0, 0}, 1.0f};
  c.inside = true;
  EXPECT_FLOAT_EQ(surface_distance(c, {0, 0.25f, 0}).distance, 0.75f);
  EXPECT_TRUE(surface_distance(c, {0, 0.25f, 0}).normal.isApprox(Vec3f(0, -1, 0)));
  // Leaving through the wall at y = 1, a quarter of the way along a 4 m step from the centre.
  EXPECT_NEAR(segment_entry(c, {0, 0, 0}, {0, 4, 0}), 0.25f, 1e-6);
  EXPECT_EQ(segment_entry(c, {0, 0, 0}, {0, 0.5f, 0}), kNoHit);
  EXPECT_TRUE(bounds(c).unbounded());
}

}  // namespace
}  // namespace plume
