#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include <plume/scene_error.hpp>

#include "effects/scene/scene_data.hpp"

namespace plume {
namespace {

const ParticlesEffect& particles_of(const SceneData& scene, std::size_t i) {
  return std::get<ParticlesEffect>(scene.effects.at(i).kind);
}

TEST(EffectsScene, EmptyObjectGivesTheDefaults) {
  const SceneData s = parse_scene_data("{}", "empty.json");
  EXPECT_EQ(s.dt, 1.0 / 240.0);
  EXPECT_EQ(s.integrator, Integrator::symplectic_euler);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.threads, 0);
  EXPECT_EQ(s.steps, 240u);
  EXPECT_TRUE(s.forces.empty());
  EXPECT_TRUE(s.planes.empty());
  EXPECT_TRUE(s.effects.empty());
}

TEST(EffectsScene, ReadsTopLevelSettings) {
  const SceneData s = parse_scene_data(R"({"dt": 0.01, "integrator": "rk4", "seed": 18446744073709551615,
                                  "threads": 3, "steps": 1e3})", "s.json");
  EXPECT_EQ(s.dt, 0.01);
  EXPECT_EQ(s.integrator, Integrator::rk4);
  EXPECT_EQ(s.seed, 18446744073709551615u);
  EXPECT_EQ(s.threads, 3);
  EXPECT_EQ(s.steps, 1000u);  // an integral float is an integer
}

TEST(EffectsScene, ForcesAndPlanesTakeTheCoreDefaults) {
  const SceneData s = parse_scene_data(R"({
      "forces": [{"type": "gravity"}, {"type": "drag"}, {"type": "wind"}, {"type": "vortex"},
                 {"type": "attractor"}],
      "planes": [{}]})", "s.json");
  ASSERT_EQ(s.forces.size(), 5u);
  EXPECT_EQ(std::get<Gravity>(s.forces[0]).g, Gravity{}.g);
  EXPECT_EQ(std::get<Drag>(s.forces[1]).k, Drag{}.k);
  EXPECT_EQ(std::get<Wind>(s.forces[2]).velocity, Wind{}.velocity);
  EXPECT_EQ(std::get<Vortex>(s.forces[3]).core_radius, Vortex{}.core_radius);
  EXPECT_EQ(std::get<Attractor>(s.forces[4]).softening, Attractor{}.softening);
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_EQ(s.planes[0].normal, Plane{}.normal);
  EXPECT_EQ(s.planes[0].restitution, Plane{}.restitution);
  EXPECT_EQ(s.planes[0].epsilon, Plane{}.epsilon);
}

TEST(EffectsScene, ReadsEveryForceField) {
  const SceneData s = parse_scene_data(R"({"forces": [
      {"type": "gravity", "g": [0, -1.5, 0]},
      {"type": "drag", "k": 0.25},
      {"type": "wind", "velocity": [3, 0, 0], "coefficient": 0.5, "gust_amplitude": 0.2, "gust_frequency": 2},
      {"type": "vortex", "centre": [1, 0, 0], "axis": [0, 2, 0], "strength": -1, "core_radius": 0.25},
      {"type": "attractor", "centre": [0, 2, 0], "strength": 4, "softening": 0.5}]})", "s.json");
  EXPECT_EQ(std::get<Gravity>(s.forces[0]).g, Vec3f(0, -1.5f, 0));
  EXPECT_EQ(std::get<Drag>(s.forces[1]).k, 0.25f);
  const Wind& w = std::get<Wind>(s.forces[2]);
  EXPECT_EQ(w.velocity, Vec3f(3, 0, 0));
  EXPECT_EQ(w.gust_amplitude, 0.2f);
  EXPECT_EQ(w.gust_frequency, 2.0f);
  const Vortex& v = std::get<Vortex>(s.forces[3]);
  EXPECT_EQ(v.axis, Vec3f(0, 1, 0));  // normalised
  EXPECT_EQ(v.strength, -1.0f);
  const Attractor& a = std::get<Attractor>(s.forces[4]);
  EXPECT_EQ(a.centre, Vec3f(0, 2, 0));
  EXPECT_EQ(a.strength, 4.0f);
}

TEST(EffectsScene, PlaneNormalIsNormalised) {
  const SceneData s = parse_scene_data(R"({"planes": [{"point": [0, 1, 0], "normal": [3, 4, 0], "restitution": 1,
                                             "friction": 0.5, "epsilon": 0}]})", "s.json");
  EXPECT_FLOAT_EQ(s.planes[0].normal.x(), 0.6f);
  EXPECT_FLOAT_EQ(s.planes[0].normal.y(), 0.8f);
  EXPECT_EQ(s.planes[0].point, Vec3f(0, 1, 0));
  EXPECT_EQ(s.planes[0].restitution, 1.0f);
  EXPECT_EQ(s.planes[0].friction, 0.5f);
  EXPECT_EQ(s.planes[0].epsilon, 0.0f);
}

TEST(EffectsScene, GeneratedEffectDefaultsItsNameLayoutAndCount) {
  const SceneData s = parse_scene_data(R"({"effects": [{"type": "particles", "generate": {}},
                                              {"type": "particles", "name": "rain", "generate": {"count": 7}}]})",
                              "s.json");
  ASSERT_EQ(s.effects.size(), 2u);
  EXPECT_EQ(s.effects[0].name, "particles0");
  EXPECT_EQ(s.effects[1].name, "rain");
  const auto& g0 = std::get<GeneratedParticles>(particles_of(s, 0).particles);
  EXPECT_EQ(g0.layout, ParticleLayout::w1);
  EXPECT_EQ(g0.count, 10000u);
  EXPECT_EQ(particle_count(particles_of(s, 1)), 7u);
}

TEST(EffectsScene, GivenParticlesWithPinsAndSprings) {
  const SceneData s = parse_scene_data(R"({"effects": [{"type": "particles", "name": "pair",
      "particles": [{"x": [0, 1, 0], "v": [1, 2, 3], "mass": 4}, {"x": [3, 5, 0], "mass": 0}, {}],
      "springs": [{"a": 0, "b": 1, "rest": 1.5, "ks": 100, "kd": 1}, {"a": 1, "b": 0}, {"a": 2, "b": 0}],
      "forces": [{"type": "drag", "k": 1}], "planes": [{"normal": [0, 0, 1]}]}]})", "s.json");
  const ParticlesEffect& e = particles_of(s, 0);
  const auto& p = std::get<std::vector<InitialParticle>>(e.particles);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].position, Vec3f(0, 1, 0));
  EXPECT_EQ(p[0].velocity, Vec3f(1, 2, 3));
  EXPECT_EQ(p[0].inverse_mass, 0.25f);
  EXPECT_EQ(p[1].inverse_mass, 0.0f);  // pinned
  EXPECT_EQ(p[1].velocity, Vec3f::Zero());
  EXPECT_EQ(p[2].position, Vec3f::Zero());
  EXPECT_EQ(p[2].inverse_mass, 1.0f);
  ASSERT_EQ(e.springs.size(), 3u);
  EXPECT_EQ(e.springs[0].rest_length, 1.5f);
  EXPECT_EQ(e.springs[0].stiffness, 100.0f);
  EXPECT_EQ(e.springs[0].damping, 1.0f);
  EXPECT_EQ(e.springs[1].rest_length, 5.0f);  // the initial distance |(0,1,0) - (3,5,0)|
  EXPECT_EQ(e.springs[1].stiffness, DampedSpring{}.stiffness);
  EXPECT_EQ(e.springs[1].damping, DampedSpring{}.damping);
  EXPECT_EQ(e.springs[2].rest_length, 1.0f);
  ASSERT_EQ(e.forces.size(), 1u);
  EXPECT_EQ(e.planes.size(), 1u);
}

TEST(EffectsScene, LoadsTheExampleScenes) {
  const SceneData rain = load_scene_data(PLUME_SCENES_DIR "/rain.json");
  EXPECT_EQ(rain.dt, 1.0 / 240.0);
  EXPECT_EQ(rain.integrator, Integrator::symplectic_euler);
  EXPECT_EQ(rain.forces.size(), 2u);
  ASSERT_EQ(rain.planes.size(), 1u);
  EXPECT_EQ(rain.planes[0].restitution, 0.5f);
  EXPECT_EQ(rain.planes[0].friction, 0.0f);
  ASSERT_EQ(rain.effects.size(), 1u);
  EXPECT_EQ(particle_count(std::get<ParticlesEffect>(rain.effects[0].kind)), 10000u);

  const SceneData pendulum = load_scene_data(PLUME_SCENES_DIR "/pendulum.json");
  ASSERT_EQ(pendulum.effects.size(), 1u);
  const ParticlesEffect& chain = std::get<ParticlesEffect>(pendulum.effects[0].kind);
  EXPECT_FALSE(chain.springs.empty());
  EXPECT_EQ(std::get<std::vector<InitialParticle>>(chain.particles)[0].inverse_mass, 0.0f);
}

TEST(EffectsScene, ReadsTheLightWithItsDefaults) {
  const SceneData plain = parse_scene_data("{}", "plain.json");
  EXPECT_EQ(plain.light.direction, (Float3{-0.35f, 0.8f, 0.5f}));
  EXPECT_EQ(plain.light.intensity, 1.0f);
  EXPECT_EQ(plain.light.ambient, 0.35f);
  EXPECT_EQ(plain.light.shadow_opacity, 1.0f);
  const SceneData lit = parse_scene_data(R"({"light": {"direction": [0, 2, 0], "ambient": 0.2, "shadow_opacity": 3}})", "lit.json");
  EXPECT_EQ(lit.light.direction, (Float3{0.0f, 1.0f, 0.0f}));  // normalised
  EXPECT_EQ(lit.light.intensity, 1.0f);
  EXPECT_EQ(lit.light.ambient, 0.2f);
  EXPECT_EQ(lit.light.shadow_opacity, 3.0f);
  const auto error = [](std::string_view text) {
    try {
      parse_scene_data(text, "lit.json");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"light": {"intensity": -1}})"), "lit.json: /light/intensity: expected a non-negative number, got -1");
  EXPECT_EQ(error(R"({"light": {"direction": [0, 0, 0]}})").rfind("lit.json: /light/direction: ", 0), 0u);
}

}  // namespace
}  // namespace plume
