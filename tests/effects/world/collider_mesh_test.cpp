// The triangles colliders are drawn with (effects/world/collider_mesh.hpp): a height field's
// vertices are its samples (every k-th of a fine one, and its last row and column), and a
// collider moved over a step is drawn where it has moved to.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "effects/world/collider_mesh.hpp"

namespace plume {
namespace {

Collider terrain(std::size_t columns, std::size_t rows) {
  HeightField field;
  field.origin = {-10.0f, 1.0f, -5.0f};
  field.size_x = 20.0f;
  field.size_z = 10.0f;
  field.height = 2.0f;
  field.columns = columns;
  field.rows = rows;
  auto grey = std::make_shared<std::vector<float>>(columns * rows);
  for (std::size_t k = 0; k < grey->size(); ++k) (*grey)[k] = static_cast<float>(k % 7) / 6.0f;
  field.grey = grey;
  Collider c;
  c.shape = field;
  return c;
}

TEST(ColliderMesh, AHeightFieldIsItsGridOfSamples) {
  const Collider c = terrain(5, 3);
  std::vector<float> p;
  std::vector<std::uint32_t> t;
  collider_mesh(c, p, t);
  ASSERT_EQ(p.size(), 5u * 3u * 3u);
  EXPECT_EQ(t.size(), 4u * 2u * 2u * 3u);  // two triangles per cell
  const HeightField& f = std::get<HeightField>(c.shape);
  for (std::size_t j = 0; j < 3; ++j) {
    for (std::size_t i = 0; i < 5; ++i) {
      const float* v = p.data() + 3 * (j * 5 + i);
      EXPECT_FLOAT_EQ(v[0], -10.0f + 5.0f * static_cast<float>(i));
      EXPECT_FLOAT_EQ(v[1], 1.0f + 2.0f * (*f.grey)[j * 5 + i]);
      EXPECT_FLOAT_EQ(v[2], -5.0f + 5.0f * static_cast<float>(j));
    }
  }
}

TEST(ColliderMesh, AFineHeightFieldIsDrawnAtEveryKthSampleAndItsEdges) {
  // 1000 x 300 samples: every 8th along x (125 steps, then the last), every 3rd along z.
  const Collider c = terrain(1000, 300);
  std::vector<float> p;
  std::vector<std::uint32_t> t;
  collider_mesh(c, p, t);
  const std::size_t vertices = p.size() / 3;
  EXPECT_LE(vertices, 129u * 129u);
  const auto x_of = [&](std::size_t v) { return p[3 * v]; };
  const auto z_of = [&](std::size_t v) { return p[3 * v + 2]; };
  EXPECT_FLOAT_EQ(x_of(0), -10.0f);
  EXPECT_FLOAT_EQ(z_of(0), -5.0f);
  EXPECT_FLOAT_EQ(x_of(vertices - 1), 10.0f) << "the last column is drawn";
  EXPECT_FLOAT_EQ(z_of(vertices - 1), 5.0f) << "the last row is drawn";
  for (const std::uint32_t corner : t) EXPECT_LT(corner, vertices);
}

TEST(ColliderMesh, AColliderMovedOverAStepIsMeshedWhereItIsNow) {
  Collider rock;
  rock.name = "rock";
  rock.shape = SolidSphere{{0.0f, 0.0f, 0.0f}, 1.0f};
  Collider slab;
  slab.shape = SolidBox{{0.0f, -1.0f, 0.0f}, {3.0f, 0.1f, 3.0f}, Eigen::Matrix3f::Identity()};
  std::vector<Collider> colliders = {rock, slab};
  ColliderViews views;
  views.update(colliders);
  const std::vector<float> before(views.views()[0].positions.begin(), views.views()[0].positions.end());
  colliders[0].velocity = {2.0f, 0.0f, 0.0f};
  move_kinematically(colliders[0], 0.5f);
  views.update(colliders);
  ASSERT_EQ(views.views()[0].positions.size(), before.size());
  for (std::size_t k = 0; k < before.size(); k += 3) {
    EXPECT_FLOAT_EQ(views.views()[0].positions[k], before[k] + 1.0f);
    EXPECT_FLOAT_EQ(views.views()[0].positions[k + 1], before[k + 1]);
  }
  EXPECT_EQ(views.views()[0].name, "rock");
}

}  // namespace
}  // namespace plume
