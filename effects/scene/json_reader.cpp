#include "effects/scene/json_reader.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <string>

#include <plume/scene_error.hpp>

#include "effects/scene/closest_match.hpp"
#include "effects/scene/json_document.hpp"

namespace plume {
namespace {

// Integers above 2^53 are not all representable as doubles, so an integral float beyond
// it may not be the integer its text spelled.
constexpr double kLargestExactInteger = 9007199254740992.0;

std::string join(std::span<const std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

}  // namespace

JsonNode::JsonNode(const nlohmann::json& value, std::string pointer, const std::string& source)
    : value_(&value), pointer_(std::move(pointer)), source_(&source) {}

void JsonNode::fail(std::string_view message) const {
  std::string text = *source_ + ": ";
  if (!pointer_.empty()) text += pointer_ + ": ";
  text += message;
  throw SceneError(text);
}

std::string JsonNode::kind() const {
  switch (value_->type()) {
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::null: return "null";
    default: return "a number";
  }
}

std::string JsonNode::describe() const {
  if (value_->is_number() || value_->is_boolean() || value_->is_null()) return value_->dump();
  return kind();
}

double JsonNode::number() const {
  if (!value_->is_number()) fail("expected a number, got " + kind());
  const double v = value_->get<double>();
  // JSON text cannot spell infinity and the document parser rejects overflowing literals;
  // this guards documents built any other way.
  if (!std::isfinite(v)) fail("expected a finite number, got " + describe());
  return v;
}

double JsonNode::positive_number() const {
  const double v = number();
  if (!(v > 0.0)) fail("expected a positive number, got " + describe());
  return v;
}

double JsonNode::non_negative_number() const {
  const double v = number();
  if (!(v >= 0.0)) fail("expected a non-negative number, got " + describe());
  return v;
}

float JsonNode::real() const {
  const double v = number();
  if (std::fabs(v) > std::numeric_limits<float>::max()) {
    fail("expected a number within float range (magnitude up to 3.4e38), got " + describe());
  }
  return static_cast<float>(v);
}

float JsonNode::non_negative_real() const {
  const float v = real();
  if (!(v >= 0.0f)) fail("expected a non-negative number, got " + describe());
  return v;
}

float JsonNode::positive_real() const {
  const float v = real();
  if (!(v > 0.0f)) fail("expected a positive number, got " + describe());
  return v;
}

float JsonNode::unit_interval_real() const {
  const float v = real();
  if (!(v >= 0.0f && v <= 1.0f)) fail("expected a number in [0, 1], got " + describe());
  return v;
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + describe());
  return value_->get<bool>();
}

std::optional<std::uint64_t> JsonNode::as_unsigned() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_float()) {
    const double v = value_->get<double>();
    if (v >= 0.0 && v <= kLargestExactInteger && std::floor(v) == v) return static_cast<std::uint64_t>(v);
  }
  return std::nullopt;  // negative integers are number_integer in nlohmann's DOM
}

std::uint64_t JsonNode::unsigned_integer() const {
  if (!value_->is_number()) fail("expected a non-negative integer, got " + kind());
  const std::optional<std::uint64_t> v = as_unsigned();
  if (!v) fail("expected a non-negative integer, got " + describe());
  return *v;
}

std::uint64_t JsonNode::positive_integer() const {
  if (!value_->is_number()) fail("expected a positive integer, got " + kind());
  const std::optional<std::uint64_t> v = as_unsigned();
  if (!v || *v == 0) fail("expected a positive integer, got " + describe());
  return *v;
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("expected a string, got " + describe());
  return value_->get<std::string>();
}

Vec3f JsonNode::vec3() const {
  if (!value_->is_array()) fail("expected an array of 3 numbers, got " + describe());
  if (value_->size() != 3) fail("expected an array of 3 numbers, got an array of " + std::to_string(value_->size()));
  const std::vector<JsonNode> items = elements();
  return Vec3f(items[0].real(), items[1].real(), items[2].real());
}

Vec3f JsonNode::direction() const {
  const Vec3f v = vec3();
  // In double, so that tiny but non-zero components do not underflow to a zero length.
  const Eigen::Vector3d d = v.cast<double>();
  const double length = d.norm();
  if (!(length > 0.0)) fail("expected a non-zero direction, got " + value_->dump());
  return (d / length).cast<float>();
}

std::vector<JsonNode> JsonNode::elements() const {
  if (!value_->is_array()) fail("expected an array, got " + describe());
  std::vector<JsonNode> items;
  items.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    items.emplace_back((*value_)[i], json_pointer_child(pointer_, std::to_string(i)), *source_);
  }
  return items;
}

JsonObject JsonNode::object() const {
  if (!value_->is_object()) fail("expected an object, got " + describe());
  return JsonObject(*this);
}

JsonObject JsonNode::object(std::initializer_list<std::string_view> keys) const {
  JsonObject o = object();
  o.allow_only(keys);
  return o;
}

JsonObject::JsonObject(JsonNode node) : node_(std::move(node)) {}

void JsonObject::allow_only(std::initializer_list<std::string_view> keys) const {
  allow_only(std::span<const std::string_view>(keys.begin(), keys.size()));
}

void JsonObject::allow_only(std::span<const std::string_view> keys) const {
  for (const auto& [key, member] : node_.value().items()) {
    bool known = false;
    for (std::string_view k : keys) known = known || k == key;
    if (known) continue;
    const JsonNode unknown(member, json_pointer_child(node_.pointer(), key), node_.source());
    if (const auto suggestion = closest_match(key, keys)) {
      unknown.fail("unknown key (did you mean \"" + std::string(*suggestion) + "\"?)");
    }
    unknown.fail("unknown key (valid keys: " + join(keys) + ")");
  }
}

std::optional<JsonNode> JsonObject::find(std::string_view key) const {
  const auto it = node_.value().find(key);
  if (it == node_.value().end()) return std::nullopt;
  return JsonNode(*it, json_pointer_child(node_.pointer(), key), node_.source());
}

JsonNode JsonObject::at(std::string_view key) const {
  std::optional<JsonNode> member = find(key);
  if (!member) node_.fail("missing key \"" + std::string(key) + "\"");
  return *std::move(member);
}

}  // namespace plume
