// Every class of scene error names the file and the JSON path of the culprit.
#include <gtest/gtest.h>

#include <string>

#include <plume/scene.hpp>

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_scene(text, "rain.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

// A scene with one effect whose body is `body` (keys after "type").
std::string effect_error(std::string_view body) {
  return error_of(R"({"effects": [{"type": "particles", "generate": {"count": 1}}, {"type": "particles", )" +
                  std::string(body) + "}]}");
}

TEST(EffectsSceneErrors, MalformedJsonGivesLineAndColumn) {
  const std::string e = error_of("{\n  \"dt\": 0.1,\n  \"steps\": ]\n}");
  EXPECT_EQ(e.rfind("rain.json:3:12: malformed JSON: ", 0), 0u) << e;
}

TEST(EffectsSceneErrors, UnknownKeySuggestsTheNearestValidKey) {
  EXPECT_EQ(error_of(R"({"integrater": "rk4"})"), "rain.json: /integrater: unknown key (did you mean \"integrator\"?)");
  EXPECT_EQ(effect_error(R"("generate": {"cont": 5})"),
            "rain.json: /effects/1/generate/cont: unknown key (did you mean \"count\"?)");
  EXPECT_EQ(error_of(R"({"planes": [{"normal": [0, 1, 0], "restitusion": 0.5}]})"),
            "rain.json: /planes/0/restitusion: unknown key (did you mean \"restitution\"?)");
}

TEST(EffectsSceneErrors, UnknownKeyFarFromAnyListsTheValidKeys) {
  EXPECT_EQ(error_of(R"({"scenery": {}})"),
            "rain.json: /scenery: unknown key (valid keys: dt, substeps, fps, steps, duration, integrator, seed, threads, "
            "camera, light, forces, planes, colliders, collision_events, guard, effects)");
  EXPECT_EQ(effect_error(R"("particles": [{"colour": 1}])"),
            "rain.json: /effects/1/particles/0/colour: unknown key (valid keys: x, v, mass)");
}

TEST(EffectsSceneErrors, UnknownKeysAreRejectedInsideForces) {
  EXPECT_EQ(error_of(R"({"forces": [{"type": "gravity", "k": 1}]})"),
            "rain.json: /forces/0/k: unknown key (valid keys: type, g)");
}

TEST(EffectsSceneErrors, WrongTypes) {
  EXPECT_EQ(error_of(R"({"dt": "fast"})"), "rain.json: /dt: expected a number, got a string");
  EXPECT_EQ(error_of(R"({"steps": true})"), "rain.json: /steps: expected a non-negative integer, got a boolean");
  EXPECT_EQ(error_of(R"({"integrator": 4})"), "rain.json: /integrator: expected a string, got 4");
  EXPECT_EQ(error_of(R"({"effects": {}})"), "rain.json: /effects: expected an array, got an object");
  EXPECT_EQ(error_of(R"({"planes": [{"point": [0, "1", 0]}]})"),
            "rain.json: /planes/0/point/1: expected a number, got a string");
  EXPECT_EQ(error_of(R"({"planes": [{"point": [0, 1]}]})"),
            "rain.json: /planes/0/point: expected an array of 3 numbers, got an array of 2");
  EXPECT_EQ(error_of("[]"), "rain.json: expected an object, got an array");
}

TEST(EffectsSceneErrors, TrailsNeedALengthOf2To64PointsAndAPositiveWidth) {
  EXPECT_EQ(error_of(R"({"effects": [{"type": "fire", "trail": {"length": 1}}]})"),
            "rain.json: /effects/0/trail/length: expected 0 (no trail) or 2 to 64 points, got 1");
  EXPECT_EQ(error_of(R"({"effects": [{"type": "fireworks", "spark_trail": {"length": 65}}]})"),
            "rain.json: /effects/0/spark_trail/length: expected 0 (no trail) or 2 to 64 points, got 65");
  EXPECT_EQ(error_of(R"({"effects": [{"type": "smoke", "trail": {"length": 4, "width": 0}}]})"),
            "rain.json: /effects/0/trail/width: expected a positive number, got 0");
  EXPECT_EQ(error_of(R"({"effects": [{"type": "snow", "trail": {"width": 0.1}}]})"),
            "rain.json: /effects/0/trail: missing key \"length\"");
}

TEST(EffectsSceneErrors, OutOfRangeValues) {
  EXPECT_EQ(effect_error(R"("generate": {"count": -5})"),
            "rain.json: /effects/1/generate/count: expected a positive integer, got -5");
  EXPECT_EQ(effect_error(R"("generate": {"count": 2.5})"),
            "rain.json: /effects/1/generate/count: expected a positive integer, got 2.5");
  EXPECT_EQ(error_of(R"({"dt": 0})"), "rain.json: /dt: expected a positive number, got 0");
  EXPECT_EQ(error_of(R"({"dt": -0.5})"), "rain.json: /dt: expected a positive number, got -0.5");
  EXPECT_EQ(error_of(R"({"seed": -1})"), "rain.json: /seed: expected a non-negative integer, got -1");
  EXPECT_EQ(error_of(R"({"threads": 100000})"), "rain.json: /threads: expected at most 1024 threads, got 100000");
  EXPECT_EQ(error_of(R"({"planes": [{"restitution": 1.5}]})"),
            "rain.json: /planes/0/restitution: expected a number in [0, 1], got 1.5");
  EXPECT_EQ(error_of(R"({"planes": [{"friction": -1}]})"),
            "rain.json: /planes/0/friction: expected a non-negative number, got -1");
  EXPECT_EQ(error_of(R"({"planes": [{"normal": [0, 0, 0]}]})"),
            "rain.json: /planes/0/normal: expected a non-zero direction, got [0,0,0]");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "vortex", "axis": [0, 0, 0]}]})"),
            "rain.json: /forces/0/axis: expected a non-zero direction, got [0,0,0]");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "drag", "k": -0.1}]})"),
            "rain.json: /forces/0/k: expected a non-negative number, got -0.1");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "attractor", "softening": 0}]})"),
            "rain.json: /forces/0/softening: expected a positive number, got 0");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "gravity", "g": [0, -1e300, 0]}]})"),
            "rain.json: /forces/0/g/1: expected a number within float range (magnitude up to 3.4e38), got -1e+300");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "curl_noise", "every": 0}]})"),
            "rain.json: /forces/0/every: expected a positive integer, got 0");
  EXPECT_EQ(error_of(R"({"effects": [{"type": "snow", "turbulence_every": 5000}]})"),
            "rain.json: /effects/0/turbulence_every: expected 1 (every step) to 1000 steps between evaluations, got 5000");
  EXPECT_EQ(effect_error(R"("particles": [{"mass": -1}])"),
            "rain.json: /effects/1/particles/0/mass: expected 0 (pinned) or a positive mass from 1e-30 to 1e30, got -1");
}

TEST(EffectsSceneErrors, HugeNumberIsNotAFiniteNumber) {
  EXPECT_EQ(error_of(R"({"dt": 1e999})"), "rain.json: /dt: expected a finite number, got 1e999");
}

TEST(EffectsSceneErrors, UnknownNames) {
  EXPECT_EQ(error_of(R"({"effects": [{"type": "smok"}]})"),
            "rain.json: /effects/0/type: unknown effect type \"smok\" (did you mean \"smoke\"?)");
  EXPECT_EQ(error_of(R"({"integrator": "rk5"})"),
            "rain.json: /integrator: unknown integrator \"rk5\" "
            "(valid: euler, midpoint, rk4, symplectic_euler, verlet, implicit_euler, bdf2)");
  EXPECT_EQ(error_of(R"({"forces": [{"type": "gravty"}]})"),
            "rain.json: /forces/0/type: unknown force type \"gravty\" (did you mean \"gravity\"?)");
  EXPECT_EQ(effect_error(R"("generate": {"layout": "w9"})"),
            "rain.json: /effects/1/generate/layout: unknown layout \"w9\" (did you mean \"w1\"?)");
}

TEST(EffectsSceneErrors, MissingRequiredKeys) {
  EXPECT_EQ(error_of(R"({"effects": [{"name": "rain"}]})"), "rain.json: /effects/0: missing key \"type\"");
  EXPECT_EQ(error_of(R"({"forces": [{}]})"), "rain.json: /forces/0: missing key \"type\"");
  EXPECT_EQ(effect_error(R"("particles": [{}, {}], "springs": [{"a": 0}])"),
            "rain.json: /effects/1/springs/0: missing key \"b\"");
}

TEST(EffectsSceneErrors, ParticlesNeedExactlyOneSource) {
  EXPECT_EQ(effect_error(R"("name": "x")"),
            "rain.json: /effects/1: needs \"particles\" (a list) or \"generate\" (a layout)");
  EXPECT_EQ(effect_error(R"("particles": [{}], "generate": {})"),
            "rain.json: /effects/1: takes \"particles\" or \"generate\", not both");
  EXPECT_EQ(effect_error(R"("particles": [])"), "rain.json: /effects/1/particles: expected at least one particle");
}

TEST(EffectsSceneErrors, BadSprings) {
  EXPECT_EQ(effect_error(R"("particles": [{}, {"x": [1, 0, 0]}], "springs": [{"a": 0, "b": 2}])"),
            "rain.json: /effects/1/springs/0/b: particle index 2 is out of range: the effect has 2 particles");
  EXPECT_EQ(effect_error(R"("particles": [{}, {"x": [1, 0, 0]}], "springs": [{"a": 1, "b": 1}])"),
            "rain.json: /effects/1/springs/0/b: a spring joins two different particles, but both ends are 1");
  EXPECT_EQ(effect_error(R"("particles": [{}, {"x": [1, 0, 0]}], "springs": [{"a": 0, "b": 1, "ks": -1}])"),
            "rain.json: /effects/1/springs/0/ks: expected a non-negative number, got -1");
  EXPECT_EQ(effect_error(R"("generate": {"count": 2}, "springs": [{"a": 0, "b": 1}])"),
            "rain.json: /effects/1/springs: springs join given \"particles\", not a generated layout");
}

TEST(EffectsSceneErrors, EffectNamesAreUniquePlainWords) {
  EXPECT_EQ(error_of(R"({"effects": [{"type": "particles", "name": "a", "generate": {}},
                                     {"type": "particles", "name": "a", "generate": {}}]})"),
            "rain.json: /effects/1: effect name \"a\" is already taken by /effects/0");
  // A default name collides with a given one just the same.
  EXPECT_EQ(error_of(R"({"effects": [{"type": "particles", "name": "particles1", "generate": {}},
                                     {"type": "particles", "generate": {}}]})"),
            "rain.json: /effects/1: effect name \"particles1\" is already taken by /effects/0");
  EXPECT_EQ(effect_error(R"("name": "my rain", "generate": {})"),
            "rain.json: /effects/1/name: expected a name of letters, digits, '_', '-' and '.', got \"my rain\"");
}

TEST(EffectsSceneErrors, CountThatCannotFitNamesTheMemoryNeeded) {
  const std::string e = effect_error(R"("generate": {"count": 1000000000000})");
  const std::string prefix = "rain.json: /effects/1/generate/count: 1000000000000 particles need ~ ";
  EXPECT_EQ(e.rfind(prefix, 0), 0u) << e;
  EXPECT_NE(e.find(" GB, more than this machine's ", prefix.size()), std::string::npos) << e;
  EXPECT_EQ(e.substr(e.size() - 3), " GB") << e;
}

TEST(EffectsSceneErrors, MissingFile) {
  try {
    load_scene("no/such/scene.json");
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "cannot read scene file \"no/such/scene.json\": No such file or directory");
  }
}

TEST(EffectsSceneErrors, DirectoryIsNotAScene) {
  try {
    load_scene(PLUME_SCENES_DIR);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read scene file \"" PLUME_SCENES_DIR "\": Is a directory");
  }
}

}  // namespace
}  // namespace plume
