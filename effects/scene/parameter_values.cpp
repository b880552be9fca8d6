#include "effects/scene/parameter_values.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "effects/scene/named_choice.hpp"
#include "effects/world/particle_budget.hpp"

namespace plume {
namespace {

FloatRange range(const JsonNode& node, float (JsonNode::*bound)() const) {
  if (!node.value().is_array()) {
    const float v = (node.*bound)();
    return {v, v};
  }
  const std::vector<JsonNode> ends = node.elements();
  if (ends.size() != 2) {
    node.fail("expected a number or [lo, hi], got an array of " + std::to_string(ends.size()));
  }
  const FloatRange r{(ends[0].*bound)(), (ends[1].*bound)()};
  if (!(r.lo <= r.hi)) ends[1].fail("expected hi >= lo (" + ends[0].describe() + "), got " + ends[1].describe());
  return r;
}

template <std::size_t kChannels>
PiecewiseLinear<kChannels> life_curve(const JsonNode& node, float (JsonNode::*read_value)() const) {
  PiecewiseLinear<kChannels> curve;
  const std::vector<JsonNode> keys = node.elements();
  for (const JsonNode& key : keys) {
    const std::vector<JsonNode> numbers = key.elements();
    if (numbers.size() != kChannels + 1) {
      key.fail(kChannels == 1 ? "expected a key [age, value], got an array of " + std::to_string(numbers.size())
                              : "expected a key [age, r, g, b], got an array of " + std::to_string(numbers.size()));
    }
    const float at = numbers[0].unit_interval_real();
    typename PiecewiseLinear<kChannels>::Value value{};
    for (std::size_t c = 0; c < kChannels; ++c) value[c] = (numbers[c + 1].*read_value)();
    if (curve.size() == kMaxLifeCurveKeys) key.fail("expected at most 8 keys");
    if (!curve.empty() && !(at > curve.at(curve.size() - 1))) {
      const JsonNode previous = keys[curve.size() - 1].elements()[0];
      numbers[0].fail("expected an age after the previous key's (" + previous.describe() + "), got " +
                      numbers[0].describe());
    }
    curve.add_key(at, value);
  }
  return curve;
}

constexpr float kRightAngle = 90.0f;

float cone_angle(const JsonNode& node) {
  const float a = node.non_negative_real();
  if (!(a < kRightAngle)) node.fail("expected an angle in [0, 90) degrees, got " + node.describe());
  return a;
}

SpawnShape parse_point(const JsonObject& o) {
  o.allow_only({"type"});
  return PointShape{};
}
SpawnShape parse_sphere(const JsonObject& o) {
  o.allow_only({"type", "radius"});
  SphereShape s;
  s.radius = o.get("radius", s.radius, &JsonNode::non_negative_real);
  return s;
}
SpawnShape parse_box(const JsonObject& o) {
  o.allow_only({"type", "half_extents"});
  BoxShape s;
  if (const auto h = o.find("half_extents")) {
    s.half_extents = h->vec3();
    if (!(s.half_extents.minCoeff() >= 0.0f)) h->fail("expected non-negative half extents, got " + h->value().dump());
  }
  return s;
}
SpawnShape parse_disc(const JsonObject& o) {
  o.allow_only({"type", "radius", "normal"});
  DiscShape s;
  s.radius = o.get("radius", s.radius, &JsonNode::non_negative_real);
  s.normal = o.get("normal", s.normal, &JsonNode::direction);
  return s;
}
SpawnShape parse_cone(const JsonObject& o) {
  o.allow_only({"type", "height", "angle", "axis"});
  ConeShape s;
  s.height = o.get("height", s.height, &JsonNode::non_negative_real);
  s.angle_degrees = o.get("angle", s.angle_degrees, cone_angle);
  s.axis = o.get("axis", s.axis, &JsonNode::direction);
  return s;
}

using ShapeParser = SpawnShape (*)(const JsonObject&);
constexpr std::array<NamedChoice<ShapeParser>, 5> kShapes = {{
    {"point", parse_point},
    {"sphere", parse_sphere},
    {"box", parse_box},
    {"disc", parse_disc},
    {"cone", parse_cone},
}};

// A number as a scene would spell it: whole numbers without a fraction (60, not 60.0).
nlohmann::ordered_json number(double d) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (std::floor(d) == d && std::fabs(d) < kExact) return static_cast<std::int64_t>(d);
  return d;
}

// A float as the shortest decimal that reads back to it (0.3f shows as 0.3, not
// 0.30000001192092896).
nlohmann::ordered_json shown(float v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  double d = 0.0;
  std::from_chars(text, end, d);
  return number(d);
}

nlohmann::ordered_json vec(const Vec3f& v) { return nlohmann::ordered_json::array({shown(v.x()), shown(v.y()), shown(v.z())}); }

}  // namespace

FloatRange positive_range(const JsonNode& node) { return range(node, &JsonNode::positive_real); }
FloatRange non_negative_range(const JsonNode& node) { return range(node, &JsonNode::non_negative_real); }

Vec3f colour(const JsonNode& node) {
  const Vec3f c = node.vec3();
  if (!(c.minCoeff() >= 0.0f)) node.fail("expected a colour [r, g, b] with components >= 0, got " + node.value().dump());
  return c;
}

ColourRange colour_range(const JsonNode& node) {
  const nlohmann::json& v = node.value();
  if (v.is_array() && !v.empty() && v[0].is_array()) {
    const std::vector<JsonNode> ends = node.elements();
    if (ends.size() != 2) node.fail("expected a colour or [from, to], got an array of " + std::to_string(ends.size()));
    return {colour(ends[0]), colour(ends[1])};
  }
  const Vec3f c = colour(node);
  return {c, c};
}

LifeCurve unit_life_curve(const JsonNode& node) { return life_curve<1>(node, &JsonNode::unit_interval_real); }
LifeCurve non_negative_life_curve(const JsonNode& node) { return life_curve<1>(node, &JsonNode::non_negative_real); }
ColourRamp colour_ramp(const JsonNode& node) { return life_curve<3>(node, &JsonNode::non_negative_real); }

SpawnShape spawn_shape(const JsonNode& node) {
  const JsonObject o = node.object();
  return choose(o.at("type"), "shape", kShapes)(o);
}

std::vector<Burst> bursts(const JsonNode& node) {
  std::vector<Burst> out;
  for (const JsonNode& item : node.elements()) {
    const JsonObject o = item.object({"time", "count"});
    Burst b;
    if (const auto time = o.find("time")) {
      b.time = time->number();
      if (!(b.time >= 0.0)) time->fail("expected a non-negative time in seconds, got " + time->describe());
    }
    const JsonNode count = o.at("count");
    const std::uint64_t n = count.positive_integer();
    if (n > 0xffffffffu) count.fail("expected at most 4294967295 particles, got " + count.describe());
    b.count = static_cast<std::uint32_t>(n);
    out.push_back(b);
  }
  return out;
}

std::vector<Vec3f> palette(const JsonNode& node) {
  std::vector<Vec3f> out;
  for (const JsonNode& item : node.elements()) out.push_back(colour(item));
  if (out.empty()) node.fail("expected at least one colour");
  return out;
}

BlendMode blend_mode(const JsonNode& node) {
  static constexpr std::array<NamedChoice<BlendMode>, 2> kBlendModes = {{
      {"additive", BlendMode::additive},
      {"alpha", BlendMode::alpha},
  }};
  return choose(node, "blend mode", kBlendModes);
}

SpriteShape sprite_shape(const JsonNode& node) {
  static constexpr std::array<NamedChoice<SpriteShape>, 3> kShapes = {{
      {"round", SpriteShape::round},
      {"puff", SpriteShape::puff},
      {"flame", SpriteShape::flame},
  }};
  return choose(node, "sprite shape", kShapes);
}

float spread_degrees(const JsonNode& node) {
  const float a = node.non_negative_real();
  if (!(a <= 180.0f)) node.fail("expected an angle in [0, 180] degrees, got " + node.describe());
  return a;
}

float particle_mass(const JsonNode& node) {
  const double m = node.number();
  if (!(m >= 1e-30 && m <= 1e30)) node.fail("expected a positive mass from 1e-30 to 1e30, got " + node.describe());
  return static_cast<float>(m);
}

std::optional<float> optional_height(const JsonNode& node) {
  if (node.value().is_null()) return std::nullopt;
  return node.real();
}

std::uint32_t field_every(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  if (n > 1000) node.fail("expected 1 (every step) to 1000 steps between evaluations, got " + node.describe());
  return static_cast<std::uint32_t>(n);
}

SpringParameters spring_parameters(const JsonNode& node) {
  const JsonObject o = node.object({"ks", "kd"});
  return {o.at("ks").non_negative_real(), o.at("kd").non_negative_real()};
}

std::vector<std::uint32_t> particle_indices(const JsonNode& node) {
  std::vector<std::uint32_t> out;
  for (const JsonNode& item : node.elements()) {
    const std::uint64_t i = item.unsigned_integer();
    if (i > 0xffffffffu) item.fail("expected a particle index below 2^32, got " + item.describe());
    out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

std::uint64_t particle_budget(const JsonNode& node) {
  const std::uint64_t n = node.positive_integer();
  const ColumnGroup columns = ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size;
  if (const auto problem = particle_count_problem(n, columns, physical_memory_bytes())) node.fail(*problem);
  return n;
}

nlohmann::ordered_json to_json_value(float v) { return shown(v); }
nlohmann::ordered_json to_json_value(double v) { return number(v); }
nlohmann::ordered_json to_json_value(std::uint64_t v) { return v; }
nlohmann::ordered_json to_json_value(std::uint32_t v) { return v; }
nlohmann::ordered_json to_json_value(const Vec3f& v) { return vec(v); }

nlohmann::ordered_json to_json_value(const FloatRange& r) {
  if (r.lo == r.hi) return shown(r.lo);
  return nlohmann::ordered_json::array({shown(r.lo), shown(r.hi)});
}

nlohmann::ordered_json to_json_value(const ColourRange& c) {
  if (c.from == c.to) return vec(c.from);
  return nlohmann::ordered_json::array({vec(c.from), vec(c.to)});
}

nlohmann::ordered_json to_json_value(const LifeCurve& c) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < c.size(); ++k) out.push_back(nlohmann::ordered_json::array({shown(c.at(k)), shown(c.value(k)[0])}));
  return out;
}

nlohmann::ordered_json to_json_value(const ColourRamp& c) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const auto& v = c.value(k);
    out.push_back(nlohmann::ordered_json::array({shown(c.at(k)), shown(v[0]), shown(v[1]), shown(v[2])}));
  }
  return out;
}

nlohmann::ordered_json to_json_value(const SpawnShape& s) {
  struct Writer {
    nlohmann::ordered_json operator()(const PointShape&) const { return {{"type", "point"}}; }
    nlohmann::ordered_json operator()(const SphereShape& s) const { return {{"type", "sphere"}, {"radius", shown(s.radius)}}; }
    nlohmann::ordered_json operator()(const BoxShape& s) const {
      return {{"type", "box"}, {"half_extents", vec(s.half_extents)}};
    }
    nlohmann::ordered_json operator()(const DiscShape& s) const {
      return {{"type", "disc"}, {"radius", shown(s.radius)}, {"normal", vec(s.normal)}};
    }
    nlohmann::ordered_json operator()(const ConeShape& s) const {
      return {{"type", "cone"}, {"height", shown(s.height)}, {"angle", shown(s.angle_degrees)}, {"axis", vec(s.axis)}};
    }
  };
  return std::visit(Writer{}, s);
}

nlohmann::ordered_json to_json_value(const std::vector<Burst>& bursts) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Burst& b : bursts) out.push_back({{"time", number(b.time)}, {"count", b.count}});
  return out;
}

nlohmann::ordered_json to_json_value(const std::vector<Vec3f>& p) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Vec3f& c : p) out.push_back(vec(c));
  return out;
}

nlohmann::ordered_json to_json_value(BlendMode m) { return std::string(name(m)); }
nlohmann::ordered_json to_json_value(SpriteShape s) { return std::string(name(s)); }
nlohmann::ordered_json to_json_value(bool b) { return b; }

nlohmann::ordered_json to_json_value(const SpringParameters& p) {
  nlohmann::ordered_json o;
  o["ks"] = shown(p.stiffness);
  o["kd"] = shown(p.damping);
  return o;
}

nlohmann::ordered_json to_json_value(const std::vector<std::uint32_t>& indices) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (std::uint32_t i : indices) a.push_back(i);
  return a;
}

nlohmann::ordered_json to_json_value(const std::optional<float>& v) {
  return v ? to_json_value(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace plume
