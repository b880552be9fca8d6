#include "effects/scene/scene_data.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include <plume/scene_error.hpp>
#include <plume/world_options.hpp>

#include "effects/scene/collider_parsers.hpp"
#include "effects/scene/float3_conversion.hpp"
#include "effects/scene/json_document.hpp"
#include "effects/scene/json_reader.hpp"
#include "effects/scene/named_choice.hpp"
#include "effects/scene/physics_parsers.hpp"
#include "effects/scene/text_file.hpp"

namespace plume {
namespace {

Integrator parse_integrator_name(const JsonNode& node) {
  const std::string text = node.string();
  const std::optional<Integrator> method = parse_integrator(text);
  if (!method) node.fail("unknown integrator " + node.value().dump() + " (valid: " + integrator_names() + ")");
  return *method;
}

int parse_threads(const JsonNode& node) {
  const std::uint64_t threads = node.unsigned_integer();
  if (threads > static_cast<std::uint64_t>(kMaxThreads)) {
    node.fail("expected at most " + std::to_string(kMaxThreads) + " threads, got " + node.describe());
  }
  return static_cast<int>(threads);
}

// A duration a whisker over a whole number of steps (10 s of 1/240 s steps computes as
// 2400.0000000000005) takes that many, not one more.
constexpr double kStepRounding = 1e-9;
constexpr double kMostSteps = 9007199254740992.0;  // 2^53: counts stay exact in a double

float field_of_view(const JsonNode& node) {
  const float fov = node.real();
  if (!(fov > 0.0f && fov < 180.0f)) node.fail("expected a field of view in (0, 180) degrees, got " + node.describe());
  return fov;
}

Camera parse_camera(const JsonNode& node) {
  const JsonObject o = node.object({"eye", "target", "up", "fov"});
  Camera c;
  c.eye = to_float3(o.get("eye", to_vec3f(c.eye), &JsonNode::vec3));
  c.target = to_float3(o.get("target", to_vec3f(c.target), &JsonNode::vec3));
  c.up = to_float3(o.get("up", to_vec3f(c.up), &JsonNode::direction));
  c.fov_degrees = o.get("fov", c.fov_degrees, field_of_view);
  if (c.eye == c.target) node.fail("the camera's eye and target coincide: it looks nowhere");
  return c;
}

Light parse_light(const JsonNode& node) {
  const JsonObject o = node.object({"direction", "intensity", "ambient", "shadow_opacity"});
  Light light;
  light.direction = to_float3(o.get("direction", to_vec3f(light.direction), &JsonNode::direction));
  light.intensity = o.get("intensity", light.intensity, &JsonNode::non_negative_real);
  light.ambient = o.get("ambient", light.ambient, &JsonNode::non_negative_real);
  light.shadow_opacity = o.get("shadow_opacity", light.shadow_opacity, &JsonNode::non_negative_real);
  return light;
}

constexpr std::array<NamedChoice<FaultAction>, 2> kFaultActions = {{{"stop", FaultAction::stop},
                                                                     {"remove", FaultAction::remove}}};

float guard_limit(const JsonNode& node) { return static_cast<float>(node.positive_number()); }

FaultPolicy parse_guard(const JsonNode& node) {
  const JsonObject o = node.object({"on_fault", "max_position", "max_speed"});
  FaultPolicy guard;
  if (const auto action = o.find("on_fault")) guard.on_fault = choose(*action, "fault action", kFaultActions);
  guard.limits.max_position = o.get("max_position", guard.limits.max_position, guard_limit);
  guard.limits.max_speed = o.get("max_speed", guard.limits.max_speed, guard_limit);
  return guard;
}

std::size_t parse_collision_events(const JsonNode& node) {
  const JsonObject o = node.object({"budget"});
  const JsonNode budget = o.at("budget");
  const std::uint64_t n = budget.unsigned_integer();
  if (n > 10'000'000) budget.fail("expected at most 10000000 collision events a step, got " + budget.describe());
  return static_cast<std::size_t>(n);
}

std::vector<EffectSpec> parse_effects(const JsonNode& array) {
  std::vector<EffectSpec> effects;
  std::map<std::string, std::string, std::less<>> pointer_of_name;
  for (const JsonNode& item : array.elements()) {
    EffectSpec effect = parse_effect(item, effects.size());
    const auto [it, fresh] = pointer_of_name.emplace(effect.name, item.pointer());
    if (!fresh) item.fail("effect name \"" + effect.name + "\" is already taken by " + it->second);
    effects.push_back(std::move(effect));
  }
  return effects;
}

}  // namespace

SceneData parse_scene_data(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  const nlohmann::json document = parse_json_document(text, source);
  const JsonObject o = JsonNode(document, "", source).object({"dt", "substeps", "fps", "steps", "duration",
                                                              "integrator", "seed", "threads", "camera", "light", "forces",
                                                              "planes", "colliders", "collision_events", "guard",
                                                              "effects"});
  SceneData scene;
  scene.fps = o.get("fps", scene.fps, &JsonNode::positive_number);
  scene.dt = o.get("dt", scene.dt, &JsonNode::positive_number);
  if (const auto substeps = o.find("substeps")) {
    if (o.find("dt")) substeps->fail("give \"dt\" or \"substeps\", not both");
    scene.dt = 1.0 / (scene.fps * static_cast<double>(substeps->positive_integer()));
  }
  scene.steps = o.get("steps", scene.steps, &JsonNode::unsigned_integer);
  if (const auto duration = o.find("duration")) {
    if (o.find("steps")) duration->fail("give \"steps\" or \"duration\", not both");
    const double steps = std::ceil(duration->non_negative_number() / scene.dt - kStepRounding);
    if (!(steps < kMostSteps)) {
      duration->fail("expected a duration of fewer than 2^53 steps, got " + duration->describe() + " s");
    }
    scene.steps = static_cast<std::uint64_t>(std::max(steps, 0.0));
  }
  scene.integrator = o.get("integrator", scene.integrator, parse_integrator_name);
  scene.seed = o.get("seed", scene.seed, &JsonNode::unsigned_integer);
  scene.threads = o.get("threads", scene.threads, parse_threads);
  if (const auto camera = o.find("camera")) scene.camera = parse_camera(*camera);
  if (const auto light = o.find("light")) scene.light = parse_light(*light);
  if (const auto forces = o.find("forces")) scene.forces = parse_forces(*forces);
  if (const auto planes = o.find("planes")) scene.planes = parse_planes(*planes);
  if (const auto colliders = o.find("colliders")) scene.colliders = parse_colliders(*colliders);
  if (const auto events = o.find("collision_events")) scene.collision_events = parse_collision_events(*events);
  if (const auto guard = o.find("guard")) scene.guard = parse_guard(*guard);
  if (const auto effects = o.find("effects")) scene.effects = parse_effects(*effects);
  return scene;
}

EffectSpec describe_effect_spec(std::string_view type, std::string_view name) {
  nlohmann::json entry{{"type", type}};
  if (!name.empty()) entry["name"] = name;
  return parse_scene_data(nlohmann::json{{"effects", {entry}}}.dump(), "describe_effect").effects.front();
}

SceneData load_scene_data(const std::filesystem::path& path) {
  return parse_scene_data(read_text_file(path, "scene"), path.string());
}

}  // namespace plume
