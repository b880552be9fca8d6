// SceneData globals and preset entries: what they set, and the clear error each mistake gets,
// naming the file and the JSON path.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include <plume/scene_error.hpp>
#include <plume/world.hpp>

#include "core/pool_hash.hpp"
#include "effects/presets/preset_catalogue.hpp"
#include "effects/presets/smoke_preset.hpp"
#include "effects/scene/scene_data.hpp"
#include "emitters/rain_block.hpp"
#include "systems/particle_system.hpp"

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scene_data(text, "show.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

std::string effect_error(std::string_view entry) { return error_of(R"({"effects": [)" + std::string(entry) + "]}"); }

TEST(PresetScenes, GlobalsSetTheStepTheLengthAndTheCamera) {
  const SceneData scene = parse_scene_data(R"({"fps": 50, "substeps": 4, "duration": 3,
      "camera": {"eye": [1, 2, 3], "target": [0, 1, 0], "up": [0, 2, 0], "fov": 60}})", "show.json");
  EXPECT_EQ(scene.fps, 50.0);
  EXPECT_DOUBLE_EQ(scene.dt, 1.0 / 200.0);
  EXPECT_EQ(scene.steps, 600u);
  EXPECT_EQ(scene.camera.eye, (Float3{1, 2, 3}));
  EXPECT_EQ(scene.camera.target, (Float3{0, 1, 0}));
  EXPECT_EQ(scene.camera.up, (Float3{0, 1, 0}));  // normalised
  EXPECT_EQ(scene.camera.fov_degrees, 60.0f);
  EXPECT_EQ(parse_scene_data(R"({"dt": 0.01, "duration": 2.5})", "s.json").steps, 250u);
}

TEST(PresetScenes, AnEntryPlacesItsPresetAndOverridesOnlyWhatItNames) {
  const SceneData scene = parse_scene_data(R"({"effects": [{"type": "smoke", "name": "chimney", "position": [1, 5, 0],
      "velocity": [2, 0, 0], "start": 1, "end": 4, "rate": 25, "lifetime": [1, 2],
      "shape": {"type": "sphere", "radius": 0.5}, "size_over_life": [[0, 1], [1, 3]], "blend": "additive"}]})",
                                  "show.json");
  ASSERT_EQ(scene.effects.size(), 1u);
  const EffectSpec& d = scene.effects[0];
  EXPECT_EQ(d.name, "chimney");
  EXPECT_EQ(d.type, "smoke");
  EXPECT_EQ(d.placement.position, Vec3f(1, 5, 0));
  EXPECT_EQ(d.placement.velocity, Vec3f(2, 0, 0));
  EXPECT_EQ(d.placement.start, 1.0);
  EXPECT_EQ(d.placement.end, 4.0);
  const auto& p = std::get<EmitterEffect>(d.kind).parameters;
  EXPECT_EQ(p.rate, 25.0);
  EXPECT_EQ(p.lifetime.lo, 1.0f);
  EXPECT_EQ(p.lifetime.hi, 2.0f);
  EXPECT_EQ(std::get<SphereShape>(p.shape).radius, 0.5f);
  EXPECT_EQ(p.size_over_life.size(), 2u);
  EXPECT_EQ(p.blend, BlendMode::additive);
  // Everything not named keeps the preset's default.
  const EmitterEffectParameters defaults = smoke_defaults();
  EXPECT_EQ(p.lift, defaults.lift);
  EXPECT_EQ(p.turbulence, defaults.turbulence);
  EXPECT_EQ(p.alpha_over_life.size(), defaults.alpha_over_life.size());
}

TEST(PresetScenes, EveryListedDefaultReadsBackAsItself) {
  // What `plume effects` prints is valid scene text for the same value.
  for (const PresetEntry& preset : preset_catalogue()) {
    nlohmann::ordered_json entry = {{"type", preset.type}};
    for (const ParameterValue& p : preset.defaults) entry[std::string(p.name)] = p.value;
    const std::string text = R"({"effects": [)" + entry.dump() + "]}";
    const SceneData scene = parse_scene_data(text, "show.json");
    const std::vector<ParameterValue> read = parameter_values(scene.effects[0]);
    ASSERT_EQ(read.size(), preset.defaults.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
      EXPECT_EQ(read[i].value, preset.defaults[i].value) << preset.type << " " << read[i].name;
    }
  }
}

TEST(PresetScenes, UnknownPresetsAreNamed) {
  EXPECT_EQ(effect_error(R"({"type": "smok"})"),
            "show.json: /effects/0/type: unknown effect type \"smok\" (did you mean \"smoke\"?)");
  EXPECT_EQ(effect_error(R"({"type": "rain"})"),
            "show.json: /effects/0/type: unknown effect type \"rain\" (valid: particles, smoke, fire, snow, fireworks, cloth, jello, fluid)");
}

TEST(PresetScenes, NegativeRateIsRejected) {
  EXPECT_EQ(effect_error(R"({"type": "fire", "rate": -5})"),
            "show.json: /effects/0/rate: expected a non-negative number, got -5");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "rate": -1})"),
            "show.json: /effects/0/rate: expected a non-negative number, got -1");
}

TEST(PresetScenes, EndBeforeStartIsRejected) {
  EXPECT_EQ(effect_error(R"({"type": "snow", "start": 2, "end": 1})"),
            "show.json: /effects/0/end: expected an end after the start (2 s), got 1");
  EXPECT_EQ(effect_error(R"({"type": "snow", "end": 0})"),
            "show.json: /effects/0/end: expected an end after the start (0 s), got 0");
  EXPECT_EQ(effect_error(R"({"type": "snow", "start": -1})"),
            "show.json: /effects/0/start: expected a non-negative number, got -1");
}

TEST(PresetScenes, MalformedSceneGivesLineAndColumn) {
  const std::string e = error_of("{\"effects\": [{\"type\": \"smoke\",\n  \"rate\": }]}");
  EXPECT_EQ(e.rfind("show.json:2:11: malformed JSON: ", 0), 0u) << e;
}

TEST(PresetScenes, UnknownParametersSuggestTheNearest) {
  EXPECT_EQ(effect_error(R"({"type": "smoke", "rat": 5})"),
            "show.json: /effects/0/rat: unknown key (did you mean \"rate\"?)");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark": 5})"),
            "show.json: /effects/0/spark: unknown key (did you mean \"sparks\"?)");
  EXPECT_EQ(effect_error(R"({"type": "particles", "generate": {}, "start": 1})").rfind(
                "show.json: /effects/0/start: unknown key", 0),
            0u);
}

TEST(PresetScenes, ParameterValuesAreChecked) {
  EXPECT_EQ(effect_error(R"({"type": "smoke", "lifetime": [3, 2]})"),
            "show.json: /effects/0/lifetime/1: expected hi >= lo (3), got 2");
  EXPECT_EQ(effect_error(R"({"type": "smoke", "lifetime": 0})"),
            "show.json: /effects/0/lifetime: expected a positive number, got 0");
  EXPECT_EQ(effect_error(R"({"type": "fire", "alpha_over_life": [[0.5, 1], [0.2, 0]]})"),
            "show.json: /effects/0/alpha_over_life/1/0: expected an age after the previous key's (0.5), got 0.2");
  EXPECT_EQ(effect_error(R"({"type": "fire", "alpha_over_life": [[0, 2]]})"),
            "show.json: /effects/0/alpha_over_life/0/1: expected a number in [0, 1], got 2");
  EXPECT_EQ(effect_error(R"({"type": "fire", "shape": {"type": "cube"}})"),
            "show.json: /effects/0/shape/type: unknown shape \"cube\" (valid: point, sphere, box, disc, cone)");
  EXPECT_EQ(effect_error(R"({"type": "fire", "shape": {"type": "cone", "angle": 90}})"),
            "show.json: /effects/0/shape/angle: expected an angle in [0, 90) degrees, got 90");
  EXPECT_EQ(effect_error(R"({"type": "fire", "spread": 200})"),
            "show.json: /effects/0/spread: expected an angle in [0, 180] degrees, got 200");
  EXPECT_EQ(effect_error(R"({"type": "fire", "blend": "screen"})"),
            "show.json: /effects/0/blend: unknown blend mode \"screen\" (valid: additive, alpha)");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "sparks": 0})"),
            "show.json: /effects/0/sparks: expected a positive integer, got 0");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_colours": []})"),
            "show.json: /effects/0/spark_colours: expected at least one colour");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_separation": {"radius": 0}})"),
            "show.json: /effects/0/spark_separation/radius: expected a positive number, got 0");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_separation": {"radius": 0.1, "stifness": 2}})"),
            "show.json: /effects/0/spark_separation/stifness: unknown key (did you mean \"stiffness\"?)");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_on_collision": {"spread": 120}})"),
            "show.json: /effects/0/spark_on_collision/spread: expected a spread in [0, 90] degrees about the surface "
            "normal, got 120");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_on_collision": {"kill": true, "stick": true}})"),
            "show.json: /effects/0/spark_on_collision/stick: a particle that is killed on impact cannot also stick: "
            "give kill or stick");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_on_collision": {"spawn": "sparks", "count": 2}})"),
            "show.json: /effects/0/spark_on_collision/spawn: expected a layer name other than the fireworks' own "
            "\"rockets\" and \"sparks\", got \"sparks\"");
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_on_collision": {"bounce": 1}})").rfind(
                "show.json: /effects/0/spark_on_collision/bounce: unknown key", 0),
            0u);
  EXPECT_EQ(effect_error(R"({"type": "fireworks", "spark_on_collision": {"spawn": "embers", "count": 2}})"),
            "no error");
  EXPECT_EQ(effect_error(R"({"type": "smoke", "bursts": [{"time": 1}]})"),
            "show.json: /effects/0/bursts/0: missing key \"count\"");
  EXPECT_EQ(effect_error(R"({"type": "smoke", "colour": [1, -1, 0]})"),
            "show.json: /effects/0/colour: expected a colour [r, g, b] with components >= 0, got [1,-1,0]");
}

TEST(PresetScenes, GlobalsThatExcludeEachOther) {
  EXPECT_EQ(error_of(R"({"dt": 0.01, "substeps": 4})"), "show.json: /substeps: give \"dt\" or \"substeps\", not both");
  EXPECT_EQ(error_of(R"({"steps": 10, "duration": 4})"), "show.json: /duration: give \"steps\" or \"duration\", not both");
  EXPECT_EQ(error_of(R"({"fps": 0})"), "show.json: /fps: expected a positive number, got 0");
  EXPECT_EQ(error_of(R"({"camera": {"fov": 180}})"),
            "show.json: /camera/fov: expected a field of view in (0, 180) degrees, got 180");
  EXPECT_EQ(error_of(R"({"camera": {"eye": [0, 0, 0], "target": [0, 0, 0]}})"),
            "show.json: /camera: the camera's eye and target coincide: it looks nowhere");
  EXPECT_EQ(error_of(R"({"camera": {"eyes": [0, 0, 0]}})"), "show.json: /camera/eyes: unknown key (did you mean \"eye\"?)");
}

}  // namespace
}  // namespace plume

namespace plume {
namespace {

// rain.json builds exactly the particle system its comment describes: W1's rain block under
// gravity and drag above a ground plane.
TEST(PresetScenes, RainSceneMatchesAParticleSystemBuiltByHand) {
  const Scene scene = load_scene(PLUME_SCENES_DIR "/rain.json");
  ParticleSystem by_hand(PoolDescription{10000, ColumnGroup{}},
                         ParticleModel{{Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.1f}}, {}, {}, {Plane{}}, {}, {}, {}});
  spawn_rain_block(by_hand.pool(), 10000);
  World world(scene, {.threads = 2});
  for (int i = 0; i < 60; ++i) {
    by_hand.step(Integrator::symplectic_euler, 1.0 / 240.0);
    world.step();
  }
  StateHash expected;
  hash_pool(by_hand.pool(), expected);
  EXPECT_EQ(world.state_hash(), expected.hex());
}

// The renderer reads a layer's sprite texture and lighting from its view: smoke is lit
// puffs, fire flames, snow plain; an entry overrides either, and a wrong value is refused.
TEST(PresetScenes, SmokeDrawsAsLitPuffsFireAsFlamesAndAnEntryOverridesEither) {
  const Scene scene = parse_scene(R"({"effects": [{"type": "smoke", "rate": 100}, {"type": "fire", "rate": 100},
      {"type": "snow", "rate": 100}, {"type": "smoke", "name": "steam", "rate": 100, "sprite": "round", "lit": false}]})",
                                  "look.json");
  World world(scene, {.threads = 1});
  world.advance(0.1);
  ASSERT_EQ(world.particles().size(), 4u);
  const auto look = [&](std::size_t i) { return std::pair{world.particles()[i].sprite, world.particles()[i].lit}; };
  EXPECT_EQ(look(0), std::pair(SpriteShape::puff, true));
  EXPECT_EQ(look(1), std::pair(SpriteShape::flame, false));
  EXPECT_EQ(look(2), std::pair(SpriteShape::round, false));
  EXPECT_EQ(look(3), std::pair(SpriteShape::round, false));
  EXPECT_EQ(effect_error(R"({"type": "smoke", "sprite": "square"})"),
            "show.json: /effects/0/sprite: unknown sprite shape \"square\" (valid: round, puff, flame)");
  EXPECT_EQ(effect_error(R"({"type": "smoke", "lit": 1})"), "show.json: /effects/0/lit: expected true or false, got 1");
}

}  // namespace
}  // namespace plume
