// The "sdf" collider: a level set written by OpenVDB's own tools, read from a scene, against
// the analytic sphere it samples, the slab it must not let through, and every bad file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <plume/scene_error.hpp>

#include "core/colliders/collider_contact.hpp"
#include "core/colliders/collider_set.hpp"
#include "effects/scene/scene_data.hpp"
#include "tests/effects/scene/level_set_files.hpp"

namespace plume {
namespace {

constexpr float kRadius = 0.5f;
constexpr float kVoxel = 0.02f;
const Vec3f kCentre{0.1f, 0.2f, -0.3f};

class SdfCollider : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("plume_sdf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  [[nodiscard]] std::filesystem::path file(const std::string& name) const { return folder_ / name; }
  [[nodiscard]] std::vector<Collider> colliders(const std::string& collider) const {
    return parse_scene_data(R"({"colliders": [)" + collider + "]}", (folder_ / "rocks.json").string()).colliders;
  }
  [[nodiscard]] Collider sphere_level_set(const std::string& extra = "") const {
    test::write_sphere_level_set(file("sphere.vdb"), "surface", kCentre, kRadius, kVoxel);
    return colliders(R"({"type": "sdf", "file": "sphere.vdb", "grid": "surface")" + extra + "}").at(0);
  }
  [[nodiscard]] std::string error(const std::string& collider) const {
    try {
      (void)colliders(collider);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "no error";
  }
  std::filesystem::path folder_;
};

Collider analytic_sphere(const Collider& like) {
  Collider c = like;
  c.shape = SolidSphere{kCentre, kRadius};
  return c;
}

// Points in the narrow band around the sphere, in every direction.
std::vector<Vec3f> band_points(int count) {
  std::mt19937 random(7);
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> offset(-2.0f * kVoxel, 2.0f * kVoxel);
  std::vector<Vec3f> points;
  for (int k = 0; k < count; ++k) {
    const Vec3f direction = Vec3f(normal(random), normal(random), normal(random)).normalized();
    points.push_back(kCentre + (kRadius + offset(random)) * direction);
  }
  return points;
}

TEST_F(SdfCollider, ASphereLevelSetHasTheAnalyticSpheresDistancesAndNormals) {
  const Collider sdf = sphere_level_set();
  const Collider exact = analytic_sphere(sdf);
  ASSERT_TRUE(std::holds_alternative<LevelSet>(sdf.shape));
  for (const Vec3f& p : band_points(500)) {
    const SurfaceDistance got = surface_distance(sdf, p), want = surface_distance(exact, p);
    EXPECT_NEAR(got.distance, want.distance, 0.5f * kVoxel) << p.transpose();
    // Half a voxel of the surface's offset over the radius, as an angle.
    EXPECT_LT(std::acos(std::min(1.0f, got.normal.dot(want.normal))), 0.5f * kVoxel / kRadius) << p.transpose();
  }
  // The broad phase's box holds the sphere and its band.
  const Aabb box = bounds(sdf);
  EXPECT_TRUE((box.lo.array() < (kCentre.array() - kRadius)).all() && (box.hi.array() > (kCentre.array() + kRadius)).all());
}

// v += g h, x += v h, then the collider: the tests' own symplectic Euler.
void fall(const Collider& c, ParticleState& p, int steps) {
  const float h = 1.0f / 240.0f;
  for (int s = 0; s < steps; ++s) {
    const ParticleState start = p;
    p.velocity.y() -= 9.81f * h;
    p.position += h * p.velocity;
    (void)collide_particle(c, Vec3f::Zero(), start, p);
  }
}

TEST_F(SdfCollider, AParticleDroppedOnItBouncesAsOnTheAnalyticSphere) {
  const Collider sdf = sphere_level_set(R"(, "restitution": 0.6, "friction": 0.2)");
  const Collider exact = analytic_sphere(sdf);
  // Off the top, so the bounce throws it sideways; 0.3 s: one hit, then flight.
  const ParticleState dropped{kCentre + Vec3f(0.15f, 1.0f, 0.05f), {0.0f, 0.0f, 0.0f}};
  ParticleState on_sdf = dropped, on_sphere = dropped;
  fall(sdf, on_sdf, 140);
  fall(exact, on_sphere, 140);
  ASSERT_GT(on_sphere.velocity.x(), 0.5f) << "the analytic sphere threw it sideways";
  EXPECT_LT((on_sdf.position - on_sphere.position).norm(), 2.0f * kVoxel);
  // Within 5 % of the speed it hit at, from 0.5 m above the top; flight adds nothing to the
  // difference.
  EXPECT_LT((on_sdf.velocity - on_sphere.velocity).norm(), 0.05f * std::sqrt(2.0f * 9.81f * 0.5f));
}

TEST_F(SdfCollider, ContainerKeepsEveryParticleInside) {
  const Collider sdf = sphere_level_set(R"(, "inside": true, "restitution": 1)");
  std::mt19937 random(3);
  std::normal_distribution<float> normal;
  for (int k = 0; k < 200; ++k) {
    const Vec3f direction = Vec3f(normal(random), normal(random), normal(random)).normalized();
    ParticleState p{kCentre, 50.0f * direction};  // 0.2 m a step: through the wall in two
    for (int s = 0; s < 20; ++s) {
      const ParticleState start = p;
      p.position += p.velocity / 240.0f;
      (void)collide_particle(sdf, Vec3f::Zero(), start, p);
      ASSERT_LT((p.position - kCentre).norm(), kRadius + 0.5f * kVoxel) << "particle " << k << " step " << s;
    }
  }
}

TEST_F(SdfCollider, NothingPassesAThinSlabAtAThousandMetresASecond) {
  // 2 cm thick, 5 mm voxels: a step of 4.2 m crosses it in a two-hundredth of the step.
  test::write_box_level_set(file("slab.vdb"), "slab", {-0.1f, -0.01f, -0.1f}, {0.1f, 0.01f, 0.1f}, 0.005f);
  const Collider slab = colliders(R"({"type": "sdf", "file": "slab.vdb", "grid": "slab", "restitution": 0})").at(0);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> across(-0.07f, 0.07f);
  for (int k = 0; k < 200; ++k) {
    const Vec3f from(across(random), 2.0f, across(random));
    const Vec3f to(across(random), -2.0f, across(random));
    const Vec3f velocity = 1000.0f * (to - from).normalized();
    const ParticleState start{from, velocity};
    ParticleState now{from + velocity / 240.0f, velocity};
    ASSERT_EQ(collide_particle(slab, Vec3f::Zero(), start, now), ContactResult::touched) << k;
    EXPECT_GT(now.position.y(), 0.01f - 0.005f) << "particle " << k << " went through";
    EXPECT_GE(now.velocity.y(), 0.0f);
  }
}

TEST_F(SdfCollider, BadFilesAndGridsAreNamedByTheirPath) {
  const std::string at = file("rocks.json").string() + ": /colliders/0/";
  const std::string missing = file("nowhere.vdb").string();
  EXPECT_EQ(error(R"({"type": "sdf", "file": "nowhere.vdb", "grid": "surface"})")
                .rfind(at + "file: cannot read level set " + missing + ": not a readable OpenVDB file", 0),
            0u);
  std::ofstream(file("text.vdb")) << "not a level set\n";
  EXPECT_EQ(error(R"({"type": "sdf", "file": "text.vdb", "grid": "surface"})")
                .rfind(at + "file: cannot read level set " + file("text.vdb").string() + ": not a readable OpenVDB file", 0),
            0u);
  EXPECT_EQ(error(R"({"type": "sdf", "file": "sphere.vdb"})"), file("rocks.json").string() + ": /colliders/0: missing key \"grid\"");
  test::write_sphere_level_set(file("sphere.vdb"), "surface", kCentre, kRadius, 0.1f);
  EXPECT_EQ(error(R"({"type": "sdf", "file": "sphere.vdb", "grid": "rock"})"),
            at + "file: cannot read level set " + file("sphere.vdb").string() + ": no grid \"rock\" (it has: surface)");
  test::write_fog_volume(file("fog.vdb"), "density");
  EXPECT_EQ(error(R"({"type": "sdf", "file": "fog.vdb", "grid": "density"})"),
            at + "file: cannot read level set " + file("fog.vdb").string() +
                ": grid \"density\" is not a level set (its class is fog volume)");
  test::write_vector_level_set(file("vectors.vdb"), "surface");
  EXPECT_EQ(error(R"({"type": "sdf", "file": "vectors.vdb", "grid": "surface"})"),
            at + "file: cannot read level set " + file("vectors.vdb").string() +
                ": grid \"surface\" is not a float grid (it is vec3s)");
}

}  // namespace
}  // namespace plume
