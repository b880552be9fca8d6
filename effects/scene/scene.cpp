// The public Scene and EffectDescription (include/plume/scene.hpp, effect_description.hpp):
// values over the SceneData and EffectSpec that scene reading makes.
#include <plume/scene.hpp>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "effects/scene/scene_access.hpp"

namespace plume {
namespace {

// Reads `entry` as the one effect of a scene, so that it gets every check a file's entry
// gets; errors name the effect ("effect \"plume\": /effects/0/rate: ...").
EffectSpec read_entry(const nlohmann::json& entry, std::string_view name) {
  const std::string source = name.empty() ? std::string("describe_effect") : "effect \"" + std::string(name) + "\"";
  return parse_scene_data(nlohmann::json{{"effects", {entry}}}.dump(), source).effects.front();
}

// A whole number is written as one, so that integer parameters ("max_particles") read it.
nlohmann::json number(double value) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < kExact) {
    return value < 0 ? nlohmann::json(static_cast<std::int64_t>(value)) : nlohmann::json(static_cast<std::uint64_t>(value));
  }
  return value;
}

}  // namespace

EffectDescription::EffectDescription(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EffectDescription::EffectDescription(const EffectDescription& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
EffectDescription::EffectDescription(EffectDescription&& other) noexcept = default;
EffectDescription& EffectDescription::operator=(const EffectDescription& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
EffectDescription& EffectDescription::operator=(EffectDescription&& other) noexcept = default;
EffectDescription::~EffectDescription() = default;

std::string_view EffectDescription::name() const noexcept { return impl_->spec.name; }
std::string_view EffectDescription::type() const noexcept { return impl_->spec.type; }

EffectDescription& EffectDescription::set_json(std::string_view key, std::string_view json) {
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(json);
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError("effect \"" + impl_->spec.name + "\": \"" + std::string(key) + "\": not JSON: " + e.what());
  }
  nlohmann::json entry = impl_->entry;
  entry[std::string(key)] = std::move(value);
  EffectSpec spec = read_entry(entry, impl_->spec.name);
  impl_->entry = std::move(entry);
  impl_->spec = std::move(spec);
  return *this;
}

EffectDescription& EffectDescription::set(std::string_view key, double value) {
  return set_json(key, number(value).dump());
}

EffectDescription& EffectDescription::set(std::string_view key, Float3 value) {
  return set_json(key, nlohmann::json{value.x, value.y, value.z}.dump());
}

EffectDescription describe_effect(std::string_view type, std::string_view name) {
  nlohmann::json entry{{"type", type}};
  if (!name.empty()) entry["name"] = name;
  EffectSpec spec = read_entry(entry, {});
  entry["name"] = spec.name;
  return SceneAccess::description(std::move(entry), std::move(spec));
}

Scene SceneAccess::scene(SceneData data) {
  Scene scene;
  *scene.data_ = std::move(data);
  return scene;
}

Scene::Scene() : data_(std::make_unique<SceneData>()) {}
Scene::Scene(const Scene& other) : data_(std::make_unique<SceneData>(*other.data_)) {}
Scene::Scene(Scene&& other) noexcept = default;
Scene& Scene::operator=(const Scene& other) {
  if (this != &other) data_ = std::make_unique<SceneData>(*other.data_);
  return *this;
}
Scene& Scene::operator=(Scene&& other) noexcept = default;
Scene::~Scene() = default;

double Scene::dt() const noexcept { return data_->dt; }
double Scene::fps() const noexcept { return data_->fps; }
std::uint64_t Scene::seed() const noexcept { return data_->seed; }
std::uint64_t Scene::steps() const noexcept { return data_->steps; }
int Scene::threads() const noexcept { return data_->threads; }
std::string_view Scene::integrator() const noexcept { return name(data_->integrator); }
const Camera& Scene::camera() const noexcept { return data_->camera; }
std::size_t Scene::effect_count() const noexcept { return data_->effects.size(); }
std::string_view Scene::effect_name(std::size_t i) const { return data_->effects.at(i).name; }
std::string_view Scene::effect_type(std::size_t i) const { return data_->effects.at(i).type; }

void Scene::set_dt(double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("Scene::set_dt needs a positive number of seconds, got " + std::to_string(dt));
  }
  data_->dt = dt;
}

void Scene::set_seed(std::uint64_t seed) noexcept { data_->seed = seed; }

void Scene::set_integrator(std::string_view name) {
  const std::optional<Integrator> method = parse_integrator(name);
  if (!method) throw SceneError("unknown integrator \"" + std::string(name) + "\" (valid: " + integrator_names() + ")");
  data_->integrator = *method;
}

void Scene::add_effect(EffectDescription effect) {
  const EffectSpec& spec = SceneAccess::spec(effect);
  for (const EffectSpec& other : data_->effects) {
    if (other.name == spec.name) throw SceneError("the scene has an effect named \"" + spec.name + "\" already");
  }
  data_->effects.push_back(spec);
}

Scene parse_scene(std::string_view text, std::string_view source_name) {
  return SceneAccess::scene(parse_scene_data(text, source_name));
}

Scene load_scene(std::string_view path) { return SceneAccess::scene(load_scene_data(std::filesystem::path(path))); }

}  // namespace plume
