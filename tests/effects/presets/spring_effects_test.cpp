// The "cloth" and "jello" scene effects: defaults, placement and pins, the scene's planes,
// colliders and wind acting on them, errors naming the JSON path, and the example scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <plume/world.hpp>

#include "effects/scene/scene_data.hpp"
#include "effects/world/world_access.hpp"
#include "systems/mechanical_energy.hpp"
#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scene(text, "cloth.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

std::string effect_error(std::string_view entry) { return error_of(R"({"effects": [)" + std::string(entry) + "]}"); }

TEST(SpringEffects, AClothEntryTakesTheDocumentedDefaults) {
  const SceneData scene = parse_scene_data(R"({"effects": [{"type": "cloth"}]})", "cloth.json");
  const ClothParameters& p = std::get<ClothEffect>(scene.effects[0].kind).parameters;
  EXPECT_EQ(scene.effects[0].name, "cloth0");
  EXPECT_EQ(p.width, 32u);
  EXPECT_EQ(p.height, 32u);
  EXPECT_EQ(p.spacing, 0.05f);
  EXPECT_EQ(p.mass, 0.001f);
  EXPECT_EQ(p.stretch.stiffness, 10000.0f);
  EXPECT_EQ(p.pinned_corners.size(), 2u);
  EXPECT_TRUE(p.pinned.empty());
  EXPECT_EQ(p.gravity, Vec3f(0.0f, -9.81f, 0.0f));
  EXPECT_EQ(p.drag, 0.0f);
}

TEST(SpringEffects, AClothIsPlacedAtItsPositionAndHeldByItsPins) {
  World world(parse_scene(R"({"effects": [{"type": "cloth", "name": "flag", "position": [5, 3, -2],
      "velocity": [0, 0, 1], "width": 4, "height": 3, "spacing": 0.5, "across": [0, 0, 1], "down": [0, -1, 0],
      "pinned_corners": ["top_left"], "pinned": [3]}]})", "cloth.json"));
  const Effect& flag = WorldAccess::impl(world).effects()[0];
  EXPECT_EQ(flag.type(), "cloth");
  const ParticlePool& pool = flag.system()->pool();
  ASSERT_EQ(pool.alive(), 12u);
  const float* inverse_mass = pool.column(Attribute::inverse_mass);
  for (std::size_t i = 0; i < 12; ++i) {
    const float column = static_cast<float>(i % 4), row = static_cast<float>(i / 4);
    EXPECT_EQ(pool.column(Attribute::px)[i], 5.0f);
    EXPECT_EQ(pool.column(Attribute::py)[i], 3.0f - 0.5f * row);
    EXPECT_EQ(pool.column(Attribute::pz)[i], -2.0f + 0.5f * column);
    const bool pinned = i == 0 || i == 3;
    EXPECT_FLOAT_EQ(inverse_mass[i], pinned ? 0.0f : 1000.0f) << i;
    EXPECT_EQ(pool.column(Attribute::vz)[i], pinned ? 0.0f : 1.0f) << "free particles start at the velocity";
  }
}

TEST(SpringEffects, ClothFallsOntoTheScenesGroundAndTheScenesWindPushesIt) {
  // Unpinned, 1 m up, in a 2 m/s wind along z: after two seconds it lies on the ground
  // (never below it) and has drifted downwind.
  World world(parse_scene(R"({"dt": 0.004166666666666667, "integrator": "implicit_euler",
      "forces": [{"type": "wind", "velocity": [0, 0, 2], "coefficient": 0.002}],
      "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0], "friction": 0.5}],
      "effects": [{"type": "cloth", "position": [0, 1, 0], "width": 8, "height": 8, "spacing": 0.1,
                   "across": [1, 0, 0], "down": [0, 0, 1], "pinned_corners": []}]})", "cloth.json"),
              {.threads = 1});
  const ParticlePool& pool = WorldAccess::impl(world).effects()[0].system()->pool();
  const float epsilon = Plane{}.epsilon;
  float lowest = 1.0f;
  for (int i = 0; i < 480; ++i) {
    world.step();
    const float* y = pool.column(Attribute::py);
    lowest = std::min(lowest, *std::min_element(y, y + pool.alive()));
  }
  EXPECT_GE(lowest, -epsilon);
  const float* y = pool.column(Attribute::py);
  EXPECT_LT(*std::max_element(y, y + pool.alive()), 0.05f) << "lying on the ground";
  const float* z = pool.column(Attribute::pz);
  EXPECT_GT(z[0], 0.01f) << "blown downwind, along +z";
  EXPECT_TRUE(state_is_finite(pool));
}

// The mean of the live particles' `a` (equal masses: their centre of mass, which the springs,
// internal forces in pairs, never move).
float mean(const ParticlePool& pool, Attribute a) {
  double sum = 0.0;
  for (float value : pool.live(a)) sum += value;
  return static_cast<float>(sum / static_cast<double>(pool.alive()));
}

TEST(SpringEffects, ClothDrapesOverTheScenesSphereAndNeverEntersIt) {
  // A flat 1.1 m square, 12 x 12 particles, unpinned, dropped from 0.5 m above a rock of
  // radius 0.4 m at the origin: it comes to rest on the rock's top with its edges hanging.
  World world(parse_scene(R"({"dt": 0.004166666666666667, "integrator": "implicit_euler",
      "colliders": [{"type": "sphere", "name": "rock", "centre": [0, 0, 0], "radius": 0.4, "friction": 0.8,
                     "restitution": 0}],
      "effects": [{"type": "cloth", "position": [-0.55, 0.9, -0.55], "width": 12, "height": 12, "spacing": 0.1,
                   "across": [1, 0, 0], "down": [0, 0, 1], "pinned_corners": []}]})", "drape.json"),
              {.threads = 2});
  const ParticlePool& pool = WorldAccess::impl(world).effects()[0].system()->pool();
  float closest = 1.0f;
  for (int i = 0; i < 480; ++i) {
    world.step();
    for (std::size_t k = 0; k < pool.alive(); ++k) {
      const Vec3f p(pool.column(Attribute::px)[k], pool.column(Attribute::py)[k], pool.column(Attribute::pz)[k]);
      closest = std::min(closest, p.norm());
    }
  }
  EXPECT_GE(closest, 0.4f - 1e-4f) << "no particle inside the rock";
  const float* y = pool.column(Attribute::py);
  const float top = *std::max_element(y, y + pool.alive());
  EXPECT_LT(top, 0.4f + 0.05f) << "resting on the rock, not above it";
  EXPECT_GT(top, 0.4f - 0.05f) << "held up by the rock";
  for (const std::size_t corner : {0u, 11u, 132u, 143u}) EXPECT_LT(y[corner], top - 0.1f) << "corner " << corner;
  EXPECT_TRUE(state_is_finite(pool));
}

TEST(SpringEffects, AJelloLandsOnTheScenesRoofAndStaysOnIt) {
  // A 3 x 3 x 3 jello 0.4 m across, dropped from 1 m onto a 2 m x 2 m box whose top is at y = 0.
  World world(parse_scene(R"({"dt": 0.004166666666666667, "integrator": "implicit_euler",
      "colliders": [{"type": "box", "centre": [0, -0.1, 0], "half_extents": [1, 0.1, 1], "friction": 0.5}],
      "effects": [{"type": "jello", "position": [-0.2, 1, -0.2], "size": 3, "spacing": 0.2}]})", "roof.json"),
              {.threads = 2});
  const ParticlePool& pool = WorldAccess::impl(world).effects()[0].system()->pool();
  float lowest = 1.0f;
  for (int i = 0; i < 480; ++i) {
    world.step();
    const float* y = pool.column(Attribute::py);
    lowest = std::min(lowest, *std::min_element(y, y + pool.alive()));
  }
  EXPECT_GE(lowest, -1e-4f) << "never through the roof";
  const float* y = pool.column(Attribute::py);
  EXPECT_LT(*std::min_element(y, y + pool.alive()), 0.01f) << "resting on it";
  EXPECT_NEAR(mean(pool, Attribute::vy), 0.0f, 0.01f);
  EXPECT_TRUE(state_is_finite(pool));
}

TEST(SpringEffects, AGravityInTheSceneReplacesTheEffectsOwnSoItFallsAtOneG) {
  // Unpinned and clear of the ground, each falls freely: its centre of mass has v = -g t and,
  // after symplectic Euler's first-order offset of g dt t / 2, y = y0 - g t^2 / 2. Before the
  // rule the scene's gravity added to the effect's own and pulled at 2 g. The scene's applies
  // even over an explicit "gravity" ("moon"), which acts only where the scene lists none.
  const std::string effects = R"("effects": [
      {"type": "cloth", "name": "sheet", "position": [0, 10, 0], "width": 4, "height": 4, "mass": 1,
       "pinned_corners": []},
      {"type": "cloth", "name": "moon", "position": [5, 10, 0], "width": 4, "height": 4, "mass": 1,
       "pinned_corners": [], "gravity": [0, -1.62, 0]},
      {"type": "jello", "name": "cube", "position": [-5, 10, 0], "size": 3, "mass": 1}]})";
  const std::string scene_gravity = R"("forces": [{"type": "gravity", "g": [0, -9.81, 0]}], )";
  const std::string step = R"({"dt": 0.001, "integrator": "symplectic_euler", )";
  for (const bool scene_lists_gravity : {true, false}) {
    World world(parse_scene(step + (scene_lists_gravity ? scene_gravity : "") + effects, "gravity.json"),
                {.threads = 1});
    std::vector<float> y0;
    for (const Effect& e : WorldAccess::impl(world).effects()) y0.push_back(mean(e.system()->pool(), Attribute::py));
    const int steps = 50;
    for (int i = 0; i < steps; ++i) world.step();
    const float t = static_cast<float>(steps * world.dt());
    for (std::size_t k = 0; k < WorldAccess::impl(world).effects().size(); ++k) {
      const Effect& e = WorldAccess::impl(world).effects()[k];
      const float g = (!scene_lists_gravity && e.name() == "moon") ? 1.62f : 9.81f;
      const ParticlePool& pool = e.system()->pool();
      EXPECT_NEAR(mean(pool, Attribute::vy), -g * t, 1e-4f * g * t) << e.name() << ", scene gravity "
                                                                    << scene_lists_gravity;
      EXPECT_NEAR(mean(pool, Attribute::py), y0[k] - 0.5f * g * t * t, g * static_cast<float>(world.dt()) * t)
          << e.name() << ", scene gravity " << scene_lists_gravity;
    }
  }
}

TEST(SpringEffects, AJelloIsALatticeAboveItsPosition) {
  World world(parse_scene(R"({"effects": [{"type": "jello", "position": [1, 2, 3], "size": 3, "spacing": 0.2}]})",
                          "jello.json"));
  const ParticlePool& pool = WorldAccess::impl(world).effects()[0].system()->pool();
  ASSERT_EQ(pool.alive(), 27u);
  EXPECT_EQ(pool.column(Attribute::py)[0], 2.0f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::px)[26], 1.4f);
  EXPECT_FLOAT_EQ(pool.column(Attribute::pz)[26], 3.4f);
  EXPECT_EQ(world.slot_stats(0).type, "jello");
}

TEST(SpringEffects, AClothAndAJelloTakeBdf2FromTheScene) {
  // "integrator": "bdf2" steps both meshes with BDF2 after an implicit Euler first step: each
  // keeps a history at the scene's step, and the dropped jello lands on the ground unbroken.
  World world(parse_scene(R"({"dt": 0.016666666666666666, "integrator": "bdf2",
      "planes": [{"point": [0, 0, 0], "normal": [0, 1, 0]}],
      "effects": [{"type": "cloth", "position": [0, 2, 0], "width": 8, "height": 8, "spacing": 0.1},
                  {"type": "jello", "position": [3, 0.5, 0], "size": 3, "spacing": 0.2}]})", "bdf2.json"),
              {.threads = 2});
  EXPECT_EQ(world.integrator(), "bdf2");
  for (int i = 0; i < 60; ++i) world.step();
  for (const Effect& e : WorldAccess::impl(world).effects()) {
    EXPECT_EQ(e.system()->spring_history().step, 1.0 / 60) << e.type();
    EXPECT_TRUE(state_is_finite(e.system()->pool())) << e.type();
    EXPECT_LT(max_spring_stretch(*e.system()), 1.2) << e.type();
  }
}

TEST(SpringEffects, BadParametersNameTheirJsonPath) {
  EXPECT_EQ(effect_error(R"({"type": "cloth", "width": 1})"),
            "cloth.json: /effects/0/width: expected from 2 to 2048 particles, got 1");
  EXPECT_EQ(effect_error(R"({"type": "cloth", "pinned": [0, 2000]})"),
            "cloth.json: /effects/0/pinned/1: particle index 2000 is outside the 32 x 32 cloth");
  EXPECT_EQ(effect_error(R"({"type": "cloth", "stretch": {"ks": 10}})"),
            "cloth.json: /effects/0/stretch: missing key \"kd\"");
  EXPECT_EQ(effect_error(R"({"type": "cloth", "shear": {"ks": -1, "kd": 0}})").rfind(
                "cloth.json: /effects/0/shear/ks: ", 0),
            0u);
  EXPECT_EQ(effect_error(R"({"type": "cloth", "pinned_corners": ["top_lft"]})"),
            "cloth.json: /effects/0/pinned_corners/0: unknown corner \"top_lft\" (did you mean \"top_left\"?)");
  EXPECT_EQ(effect_error(R"({"type": "cloth", "down": [1, 1, 0]})").rfind(
                "cloth.json: /effects/0/down: expected \"down\" perpendicular to \"across\"", 0),
            0u);
  EXPECT_EQ(effect_error(R"({"type": "cloth", "start": 1})").rfind("cloth.json: /effects/0/start: unknown key", 0), 0u);
  EXPECT_EQ(effect_error(R"({"type": "jello", "size": 200})"),
            "cloth.json: /effects/0/size: expected from 2 to 128 particles an edge, got 200");
  EXPECT_EQ(effect_error(R"({"type": "jello", "mass": 0})"),
            "cloth.json: /effects/0/mass: expected a positive mass from 1e-30 to 1e30, got 0");
}

TEST(SpringEffects, TheExampleScenesLoad) {
  const Scene cloth = load_scene(testing_support::scene_path("cloth.json"));
  EXPECT_EQ(cloth.integrator(), "implicit_euler");
  EXPECT_EQ(cloth.effect_type(0), "cloth");
  const Scene jello = load_scene(testing_support::scene_path("jello.json"));
  EXPECT_EQ(jello.effect_type(0), "jello");
}

using testing_support::ProgramRun;
using SpringEffectsCli = testing_support::PlumeProgram;

TEST_F(SpringEffectsCli, SimulateReportsStretchEnergyAndFiniteness) {
  const ProgramRun run =
      plume("simulate '" + testing_support::scene_path("cloth.json") + "' --steps 60 --report-every 30 --hash");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = testing_support::lines_of(run.out);
  ASSERT_EQ(lines.size(), 5u) << run.out;  // header, steps 0, 30 and 60, the hash
  EXPECT_EQ(lines[0].rfind("step ", 0), 0u);
  for (std::size_t i = 1; i <= 3; ++i) {
    std::istringstream row(lines[i]);
    std::uint64_t step = 0;
    double time = 0, stretch = 0, energy = 0;
    std::string effect, finite;
    row >> step >> time >> effect >> stretch >> energy >> finite;
    EXPECT_EQ(step, 30 * (i - 1));
    EXPECT_EQ(effect, "banner");
    EXPECT_GE(stretch, 1.0);
    EXPECT_LT(stretch, 1.1) << "Provot's bound";
    EXPECT_EQ(finite, "yes");
  }
}

TEST_F(SpringEffectsCli, CheckSaysWhereTheClothIsAndWhatItEndsUpWith) {
  const ProgramRun run = plume("check '" + testing_support::scene_path("cloth.json") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("\nbanner (cloth) at [-1.15, 3, 0]\n"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("pool cloth     384 particles"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  bend                   {\"ks\":50,\"kd\":0.1}"), std::string::npos) << run.out;
}

TEST_F(SpringEffectsCli, SimulateStopsWhenExplicitEulerBlowsUpTheCloth) {
  const ProgramRun run = plume("simulate '" + testing_support::scene_path("cloth.json") +
                               "' --integrator euler --steps 30 --report-every 10 --hash");
  // Explicit Euler multiplies the stiffest spring mode by |1 + i h omega| ~ h omega ~ 33 a
  // step (omega = sqrt(k (1/m_a + 1/m_b)) = 2000 rad/s): within ten steps the cloth is
  // kilometres away and the guard stops the run.
  EXPECT_EQ(run.status, 3) << run.err;
  EXPECT_NE(run.err.find("effect \"banner\" (cloth) blew up at step"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("explicit Euler adds energy to an oscillation"), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("state-hash"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace plume
