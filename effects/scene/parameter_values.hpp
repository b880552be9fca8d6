#pragma once
// The values preset parameters take, read from a scene and written back as JSON (for
// `plume effects` and `plume check`). Each reader fails with the value's JSON path:
//   ranges       a number (fixed) or [lo, hi], lo <= hi
//   colours      [r, g, b], components >= 0 (above 1 is brighter than white, for additive)
//   colour range a colour, or [from, to]: spawn colours uniform on the line between them
//   life curves  [[u, v], ...], u the normalised age in [0, 1], increasing; [] for none
//   colour ramps [[u, r, g, b], ...]
//   shapes       {"type": "point" | "sphere" | "box" | "disc" | "cone", ...}
//   bursts       [{"time": t, "count": n}, ...]
//   palettes     [[r, g, b], ...], at least one
//   springs      {"ks": stiffness N/m, "kd": damping N s/m}, both >= 0
//   indices      [i, ...], non-negative integers
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include <plume/blend_mode.hpp>
#include <plume/sprite_shape.hpp>

#include "core/vec3.hpp"
#include "effects/scene/json_reader.hpp"
#include "emitters/burst.hpp"
#include "emitters/float_range.hpp"
#include "emitters/spawn_shape.hpp"
#include "systems/life_curve.hpp"
#include "systems/spring_mesh.hpp"

namespace plume {

struct ColourRange {
  Vec3f from{1.0f, 1.0f, 1.0f};
  Vec3f to{1.0f, 1.0f, 1.0f};
};

FloatRange positive_range(const JsonNode& node);      // lo > 0
FloatRange non_negative_range(const JsonNode& node);  // lo >= 0
Vec3f colour(const JsonNode& node);
ColourRange colour_range(const JsonNode& node);
LifeCurve unit_life_curve(const JsonNode& node);          // values in [0, 1] (alpha)
LifeCurve non_negative_life_curve(const JsonNode& node);  // values >= 0 (size)
ColourRamp colour_ramp(const JsonNode& node);
SpawnShape spawn_shape(const JsonNode& node);
std::vector<Burst> bursts(const JsonNode& node);
std::vector<Vec3f> palette(const JsonNode& node);
BlendMode blend_mode(const JsonNode& node);
SpriteShape sprite_shape(const JsonNode& node);
float spread_degrees(const JsonNode& node);  // in [0, 180]
float particle_mass(const JsonNode& node);   // in [1e-30, 1e30], so 1/m and m g stay in range
std::optional<float> optional_height(const JsonNode& node);  // null for none
// Steps between a field's evaluations, 1 (every step) to 1000 (core/forces/curl_noise.hpp).
std::uint32_t field_every(const JsonNode& node);
// A pool cap: a positive count that fits one effect and this machine's memory.
std::uint64_t particle_budget(const JsonNode& node);
SpringParameters spring_parameters(const JsonNode& node);
std::vector<std::uint32_t> particle_indices(const JsonNode& node);

nlohmann::ordered_json to_json_value(float v);
nlohmann::ordered_json to_json_value(double v);
nlohmann::ordered_json to_json_value(std::uint64_t v);
nlohmann::ordered_json to_json_value(std::uint32_t v);
nlohmann::ordered_json to_json_value(const Vec3f& v);
nlohmann::ordered_json to_json_value(const FloatRange& r);
nlohmann::ordered_json to_json_value(const ColourRange& c);
nlohmann::ordered_json to_json_value(const LifeCurve& c);
nlohmann::ordered_json to_json_value(const ColourRamp& c);
nlohmann::ordered_json to_json_value(const SpawnShape& s);
nlohmann::ordered_json to_json_value(const std::vector<Burst>& b);
nlohmann::ordered_json to_json_value(const std::vector<Vec3f>& p);
nlohmann::ordered_json to_json_value(BlendMode m);
nlohmann::ordered_json to_json_value(SpriteShape s);
nlohmann::ordered_json to_json_value(bool b);
nlohmann::ordered_json to_json_value(const std::optional<float>& v);
nlohmann::ordered_json to_json_value(const SpringParameters& p);
nlohmann::ordered_json to_json_value(const std::vector<std::uint32_t>& indices);

}  // namespace plume
