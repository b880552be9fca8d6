#pragma once
// Reading a JSON document against a schema, one value at a time. Every JsonNode knows its
// JSON pointer and the file it came from, so each complaint names both:
//   rain.json: /effects/2/generate/count: expected a positive integer, got -5
// Objects are read through JsonObject, which admits only the keys a schema names and
// suggests the nearest one for a misspelling.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec3.hpp"

namespace plume {

class JsonObject;

class JsonNode {
 public:
  // `value` and `source` must outlive the node.
  JsonNode(const nlohmann::json& value, std::string pointer, const std::string& source);

  [[nodiscard]] const nlohmann::json& value() const noexcept { return *value_; }
  [[nodiscard]] const std::string& pointer() const noexcept { return pointer_; }
  [[nodiscard]] const std::string& source() const noexcept { return *source_; }

  // Throws SceneError "<source>: <pointer>: <message>" (no pointer at the top level).
  [[noreturn]] void fail(std::string_view message) const;
  // The value as a message quotes it: numbers, booleans and null verbatim, anything else
  // by its kind ("a string").
  [[nodiscard]] std::string describe() const;

  // Numbers. Floats must fit a float, since that is what the pools store.
  [[nodiscard]] double number() const;                 // finite
  [[nodiscard]] double positive_number() const;        // finite, > 0
  [[nodiscard]] double non_negative_number() const;    // finite, >= 0
  [[nodiscard]] float real() const;                    // within float range
  [[nodiscard]] float non_negative_real() const;       // >= 0
  [[nodiscard]] float positive_real() const;           // > 0
  [[nodiscard]] float unit_interval_real() const;      // in [0, 1]
  // Integers; an integral float such as 1e6 counts, up to 2^53 where doubles stay exact.
  [[nodiscard]] std::uint64_t unsigned_integer() const;  // >= 0
  [[nodiscard]] std::uint64_t positive_integer() const;  // >= 1

  [[nodiscard]] bool boolean() const;  // true or false
  [[nodiscard]] std::string string() const;
  [[nodiscard]] Vec3f vec3() const;       // [x, y, z]
  [[nodiscard]] Vec3f direction() const;  // a non-zero [x, y, z], normalised
  [[nodiscard]] std::vector<JsonNode> elements() const;  // an array's items, in order
  [[nodiscard]] JsonObject object() const;
  // An object whose keys must all be among `keys`.
  [[nodiscard]] JsonObject object(std::initializer_list<std::string_view> keys) const;

 private:
  [[nodiscard]] std::string kind() const;
  [[nodiscard]] std::optional<std::uint64_t> as_unsigned() const;

  const nlohmann::json* value_;
  std::string pointer_;
  const std::string* source_;
};

class JsonObject {
 public:
  explicit JsonObject(JsonNode node);

  [[nodiscard]] const JsonNode& node() const noexcept { return node_; }
  // Fails on the first key outside `keys`: "unknown key (did you mean "integrator"?)".
  void allow_only(std::initializer_list<std::string_view> keys) const;
  void allow_only(std::span<const std::string_view> keys) const;

  [[nodiscard]] std::optional<JsonNode> find(std::string_view key) const;
  // A required member: fails with "missing key "type"" on the object's path.
  [[nodiscard]] JsonNode at(std::string_view key) const;

  // The member read by `read` (a JsonNode member function such as &JsonNode::real), or
  // `fallback` when the key is absent: `plane.friction = o.get("friction", plane.friction,
  // &JsonNode::non_negative_real)` keeps a struct's defaults as the schema's.
  template <class T, class Reader>
  [[nodiscard]] T get(std::string_view key, T fallback, Reader read) const {
    const std::optional<JsonNode> member = find(key);
    return member ? static_cast<T>(std::invoke(read, *member)) : fallback;
  }

 private:
  JsonNode node_;
};

}  // namespace plume
