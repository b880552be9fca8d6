// The "colliders" keys of a scene and of a particles effect: what they build, and every bad
// value named by its file and JSON path.
#include <gtest/gtest.h>

#include <png.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <plume/scene_error.hpp>

#include "effects/presets/effect_builder.hpp"
#include "effects/presets/particles_effect.hpp"
#include "effects/scene/scene_data.hpp"

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scene_data(text, "rocks.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ColliderScene, ReadsEveryShapeWithItsMaterialAndMotion) {
  const SceneData scene = parse_scene_data(R"({"colliders": [
      {"type": "sphere", "name": "rock", "centre": [1, 2, 3], "radius": 0.5, "restitution": 0.2, "friction": 0.7},
      {"type": "box", "centre": [0, 1, 0], "half_extents": [2, 0.1, 1], "rotation": [0, 0, 1, 90], "inside": true},
      {"type": "capsule", "a": [0, 0, 0], "b": [0, 2, 0], "radius": 0.25, "kill": true,
       "velocity": [1, 0, 0], "angular_velocity": [0, 2, 0], "epsilon": 0.01}]})",
                                           "rocks.json");
  ASSERT_EQ(scene.colliders.size(), 3u);
  const Collider& rock = scene.colliders[0];
  EXPECT_EQ(rock.name, "rock");
  EXPECT_FLOAT_EQ(std::get<SolidSphere>(rock.shape).radius, 0.5f);
  EXPECT_FLOAT_EQ(rock.friction, 0.7f);
  const auto& box = std::get<SolidBox>(scene.colliders[1].shape);
  EXPECT_TRUE(scene.colliders[1].inside);
  // A quarter turn about z takes the box's x axis to y.
  EXPECT_NEAR((box.rotation * Vec3f::UnitX()).y(), 1.0f, 1e-6);
  const Collider& rod = scene.colliders[2];
  EXPECT_TRUE(rod.kill);
  EXPECT_EQ(rod.velocity, Vec3f(1, 0, 0));
  EXPECT_EQ(rod.angular_velocity, Vec3f(0, 2, 0));
  EXPECT_FLOAT_EQ(rod.epsilon, 0.01f);
}

TEST(ColliderScene, AParticlesEffectCollidesWithTheScenesCollidersThenItsOwn) {
  const SceneData scene = parse_scene_data(R"({
      "colliders": [{"type": "sphere", "radius": 1}],
      "effects": [{"type": "particles", "particles": [{"x": [0, 3, 0]}],
                   "colliders": [{"type": "box", "half_extents": [1, 1, 1]}]}]})",
                                           "rocks.json");
  const auto& effect = std::get<ParticlesEffect>(scene.effects[0].kind);
  ParticleSystem system = build_system(effect, scene.forces, scene.planes, scene.colliders);
  ASSERT_EQ(system.model().colliders.colliders().size(), 2u);
  EXPECT_TRUE(std::holds_alternative<SolidSphere>(system.model().colliders.colliders()[0].shape));
  EXPECT_TRUE(std::holds_alternative<SolidBox>(system.model().colliders.colliders()[1].shape));
}

TEST(ColliderScene, BadShapesAreNamedByTheirPath) {
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "sphere", "radius": 0}]})"),
            "rocks.json: /colliders/0/radius: expected a positive number, got 0");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "capsule", "radius": -1}]})"),
            "rocks.json: /colliders/0/radius: expected a positive number, got -1");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "box", "half_extents": [1, -1, 1]}]})"),
            "rocks.json: /colliders/0/half_extents: expected half extents of at least 0, got a negative one");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "box", "rotation": [0, 0, 0, 45]}]})"),
            "rocks.json: /colliders/0/rotation: expected a non-zero rotation axis");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "box", "rotation": [0, 1, 0]}]})"),
            "rocks.json: /colliders/0/rotation: expected [ax, ay, az, degrees]");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "sphere", "inside": 1}]})"),
            "rocks.json: /colliders/0/inside: expected true or false, got 1");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "sphere", "restitution": 2}]})"),
            "rocks.json: /colliders/0/restitution: expected a number in [0, 1], got 2");
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "sphere", "half_extents": [1, 1, 1]}]})").rfind(
                "rocks.json: /colliders/0/half_extents: unknown key", 0),
            0u);
  EXPECT_EQ(error_of(R"({"colliders": [{"type": "cone"}]})").rfind("rocks.json: /colliders/0/type: ", 0), 0u);
}

TEST(ColliderScene, BadCollisionKeysNameTheirPath) {
  const auto snow = [](const std::string& on_collision) {
    return error_of(R"({"effects": [{"type": "snow", "on_collision": )" + on_collision + "}]}");
  };
  EXPECT_EQ(snow(R"({"spread": 120})"),
            "rocks.json: /effects/0/on_collision/spread: expected a spread in [0, 90] degrees about the surface "
            "normal, got 120");
  EXPECT_EQ(snow(R"({"kill": 1})"), "rocks.json: /effects/0/on_collision/kill: expected true or false, got 1");
  EXPECT_EQ(snow(R"({"kill": true, "stick": true})"),
            "rocks.json: /effects/0/on_collision/stick: a particle that is killed on impact cannot also stick: give "
            "kill or stick");
  EXPECT_EQ(snow(R"({"count": -2})").rfind("rocks.json: /effects/0/on_collision/count: ", 0), 0u);
  EXPECT_EQ(snow(R"({"spawn": ""})"),
            "rocks.json: /effects/0/on_collision/spawn: expected the children's layer name, got an empty string");
  EXPECT_EQ(snow(R"({"budget": 0})").rfind("rocks.json: /effects/0/on_collision/budget: ", 0), 0u);
  EXPECT_EQ(snow(R"({"lifetime": [0, 1]})"),
            "rocks.json: /effects/0/on_collision/lifetime/0: expected a positive number, got 0");
  EXPECT_EQ(snow(R"({"bounce": 1})").rfind("rocks.json: /effects/0/on_collision/bounce: unknown key", 0), 0u);
  EXPECT_EQ(snow("[]").rfind("rocks.json: /effects/0/on_collision: ", 0), 0u);
  EXPECT_EQ(error_of(R"({"collision_events": {"budget": -1}})").rfind("rocks.json: /collision_events/budget: ", 0), 0u);
  EXPECT_EQ(error_of(R"({"collision_events": {}})"), "rocks.json: /collision_events: missing key \"budget\"");
  EXPECT_EQ(error_of(R"({"collision_events": {"budget": 64}, "effects": [{"type": "snow", "on_collision": null}]})"),
            "no error");
}

TEST(ColliderScene, TheCollidersSceneKeepsItsRainAndSplashesOnTheTerrain) {
  const SceneData scene = load_scene_data(PLUME_SCENES_DIR "/colliders.json");
  ASSERT_EQ(scene.colliders.size(), 7u);
  EXPECT_TRUE(std::holds_alternative<LevelSet>(scene.colliders[6].shape));
  const auto& terrain = std::get<HeightField>(scene.colliders[0].shape);
  EXPECT_EQ(terrain.columns, 64u);
  EXPECT_EQ(terrain.rows, 64u);
  ASSERT_EQ(scene.effects[0].name, "rain");
  Effect rain = build_effect(scene.effects[0], SceneContext{scene.forces, scene.planes, scene.dt, scene.seed, scene.colliders});
  // 1 s: the rain lands from 0.55 s on and splashes.
  for (int s = 0; s < 240; ++s) rain.step(scene.integrator, scene.dt);
  ASSERT_EQ(rain.layers().size(), 2u);
  EXPECT_GT(rain.system(1)->pool().alive(), 100u) << "splashes";
  std::size_t under = 0;
  for (std::size_t layer = 0; layer < 2; ++layer) {
    const ParticlePool& pool = rain.system(layer)->pool();
    for (std::size_t i = 0; i < pool.alive(); ++i) {
      const Vec3f p(pool.column(Attribute::px)[i], pool.column(Attribute::py)[i], pool.column(Attribute::pz)[i]);
      under += surface_distance(scene.colliders[0], p).distance < -1e-3f ? 1 : 0;
    }
  }
  EXPECT_EQ(under, 0u);
}

// A scene folder with grey PNGs written by libpng itself.
class HeightFieldScene : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("plume_height_field_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // A width x height PNG of `format` (PNG_FORMAT_GRAY: 8 bits, PNG_FORMAT_LINEAR_Y: 16).
  void write(const std::string& name, std::uint32_t format, std::uint32_t width, std::uint32_t height,
             const void* pixels) const {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = width;
    image.height = height;
    image.format = format;
    ASSERT_NE(png_image_write_to_file(&image, (folder_ / name).c_str(), 0, pixels, 0, nullptr), 0) << image.message;
  }
  [[nodiscard]] SceneData scene(const std::string& collider) const {
    return parse_scene_data(R"({"colliders": [)" + collider + "]}", (folder_ / "rocks.json").string());
  }
  [[nodiscard]] std::string error(const std::string& collider) const {
    try {
      (void)scene(collider);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "no error";
  }
  std::filesystem::path folder_;
};

TEST_F(HeightFieldScene, ReadsEightAndSixteenBitGreyBesideTheSceneFile) {
  const std::uint8_t eight[6] = {0, 51, 255, 0, 51, 255};
  write("ramp8.png", PNG_FORMAT_GRAY, 3, 2, eight);
  const SceneData s = scene(R"({"type": "heightfield", "image": "ramp8.png", "origin": [-1, 2, -1],
                                "size": [4, 2], "height": 5})");
  const auto& f = std::get<HeightField>(s.colliders[0].shape);
  EXPECT_EQ(f.columns, 3u);
  EXPECT_EQ(f.rows, 2u);
  EXPECT_FLOAT_EQ((*f.grey)[1], 0.2f);
  // y = origin.y + h grey: over the middle column, 2 + 5 * 0.2 = 3.
  const SurfaceDistance d = surface_distance(f, {1, 4, 0});
  EXPECT_NEAR(d.distance / d.normal.y(), 1.0f, 1e-5);

  const std::uint16_t sixteen[4] = {0, 65535, 13107, 65535};
  write("ramp16.png", PNG_FORMAT_LINEAR_Y, 2, 2, sixteen);
  const SceneData s16 = scene(R"({"type": "heightfield", "image": "ramp16.png"})");
  const auto& g = std::get<HeightField>(s16.colliders[0].shape);
  EXPECT_FLOAT_EQ((*g.grey)[2], 0.2f);
}

TEST_F(HeightFieldScene, AMissingMalformedOrColourImageIsNamedWithItsPath) {
  const std::string missing = error(R"({"type": "heightfield", "image": "nowhere.png"})");
  EXPECT_EQ(missing, (folder_ / "rocks.json").string() + ": /colliders/0/image: cannot read height field \"" +
                         (folder_ / "nowhere.png").string() + "\": No such file or directory");
  std::ofstream(folder_ / "junk.png") << "not a png at all";
  const std::string junk = error(R"({"type": "heightfield", "image": "junk.png"})");
  EXPECT_NE(junk.find("/colliders/0/image: cannot read height field \"" + (folder_ / "junk.png").string()),
            std::string::npos)
      << junk;
  const std::uint8_t rgb[12] = {};
  write("colour.png", PNG_FORMAT_RGB, 2, 2, rgb);
  EXPECT_NE(error(R"({"type": "heightfield", "image": "colour.png"})").find("expected an 8- or 16-bit grey PNG"),
            std::string::npos);
  const std::uint8_t one[1] = {0};
  write("dot.png", PNG_FORMAT_GRAY, 1, 1, one);
  EXPECT_NE(error(R"({"type": "heightfield", "image": "dot.png"})").find("at least 2 x 2 samples"), std::string::npos);
  EXPECT_NE(error(R"({"type": "heightfield", "image": "dot.png", "inside": true})").find("/colliders/0/inside: a height field cannot be a container"),
            std::string::npos);
  const std::uint8_t square[4] = {0, 0, 0, 0};
  write("flat.png", PNG_FORMAT_GRAY, 2, 2, square);
  EXPECT_NE(error(R"({"type": "heightfield", "image": "flat.png", "size": [1, 0]})").find("/colliders/0/size/1: expected a positive number, got 0"),
            std::string::npos);
}

}  // namespace
}  // namespace plume
