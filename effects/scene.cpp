#include "effects/scene.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>

#include "effects/json_document.hpp"
#include "effects/json_reader.hpp"
#include "effects/physics_parsers.hpp"
#include "effects/scene_error.hpp"
#include "effects/world_options.hpp"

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

std::vector<EffectDescription> parse_effects(const JsonNode& array) {
  std::vector<EffectDescription> effects;
  std::map<std::string, std::string, std::less<>> pointer_of_name;
  for (const JsonNode& item : array.elements()) {
    EffectDescription effect = parse_effect(item, effects.size());
    const auto [it, fresh] = pointer_of_name.emplace(effect.name, item.pointer());
    if (!fresh) item.fail("effect name \"" + effect.name + "\" is already taken by " + it->second);
    effects.push_back(std::move(effect));
  }
  return effects;
}

}  // namespace

Scene parse_scene(std::string_view text, std::string_view source_name) {
  const std::string source(source_name);
  const nlohmann::json document = parse_json_document(text, source);
  const JsonObject o = JsonNode(document, "", source).object(
      {"dt", "integrator", "seed", "threads", "steps", "forces", "planes", "effects"});
  Scene scene;
  scene.dt = o.get("dt", scene.dt, &JsonNode::positive_number);
  scene.integrator = o.get("integrator", scene.integrator, parse_integrator_name);
  scene.seed = o.get("seed", scene.seed, &JsonNode::unsigned_integer);
  scene.threads = o.get("threads", scene.threads, parse_threads);
  scene.steps = o.get("steps", scene.steps, &JsonNode::unsigned_integer);
  if (const auto forces = o.find("forces")) scene.forces = parse_forces(*forces);
  if (const auto planes = o.find("planes")) scene.planes = parse_planes(*planes);
  if (const auto effects = o.find("effects")) scene.effects = parse_effects(*effects);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  const auto unreadable = [&path] {
    return SceneError("cannot read scene file \"" + path.string() + "\": " + std::strerror(errno));
  };
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!file) throw unreadable();
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) text.append(buffer, got);
  // A directory opens fine and fails on the first read (EISDIR).
  if (std::ferror(file.get())) throw unreadable();
  return parse_scene(text, path.string());
}

}  // namespace plume
