// Forces between particles and fluids in a scene: bad values fail at their JSON paths.
#include <gtest/gtest.h>

#include <string>

#include <plume/scene.hpp>

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scene(text, "pond.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

// A scene of one "particles" effect with these forces.
std::string forces_error(std::string_view forces) {
  return error_of(R"({"effects": [{"type": "particles", "generate": {"count": 1}, "forces": [)" + std::string(forces) +
                  "]}]}");
}

// A scene of one "fluid" effect with this block and spacing.
std::string fluid_error(std::string_view block, std::string_view spacing) {
  return error_of(R"({"effects": [{"type": "fluid", "block": )" + std::string(block) + R"(, "spacing": )" +
                  std::string(spacing) + "}]}");
}

TEST(InteractionSceneErrors, AZeroRadiusIsRefused) {
  EXPECT_EQ(forces_error(R"({"type": "separation", "radius": 0})"),
            "pond.json: /effects/0/forces/0/radius: expected a positive number, got 0");
  EXPECT_EQ(forces_error(R"({"type": "flocking", "radius": -1})"),
            "pond.json: /effects/0/forces/0/radius: expected a positive number, got -1");
  EXPECT_EQ(forces_error(R"({"type": "flocking", "max_speed": 0})"),
            "pond.json: /effects/0/forces/0/max_speed: expected a positive number, got 0");
}

TEST(InteractionSceneErrors, ForcesBetweenParticlesBelongToAnEffect) {
  EXPECT_EQ(error_of(R"({"forces": [{"type": "separation", "radius": 1}]})"),
            "pond.json: /forces/0: a force between particles acts within one effect: list it in that effect's "
            "\"forces\"");
  EXPECT_EQ(forces_error(R"({"type": "separation", "radius": 1})"), "no error");
}

TEST(InteractionSceneErrors, AFluidBlockMustBeABlockAtAPositiveSpacing) {
  EXPECT_EQ(fluid_error(R"({"min": [0, 1, 0], "max": [1, 0, 1]})", "0.1"),
            "pond.json: /effects/0/block: min must be below max on every axis, but y runs from 1 to 0");
  EXPECT_EQ(fluid_error(R"({"min": [0, 0, 0], "max": [1, 1, 1]})", "0"),
            "pond.json: /effects/0/spacing: expected a positive number, got 0");
  EXPECT_EQ(fluid_error(R"({"min": [0, 0, 0], "max": [1, 1, 1]})", "1e-5"),
            "pond.json: /effects/0/spacing: fills the block with 1e+15 particles, more than the 268435456 a fluid "
            "may hold");
  EXPECT_EQ(fluid_error(R"({"min": [0, 0, 0], "max": [1, 1, 1]})", "0.1"), "no error");
}

}  // namespace
}  // namespace plume
