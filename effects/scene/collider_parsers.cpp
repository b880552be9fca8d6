#include "effects/scene/collider_parsers.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "effects/scene/grey_png.hpp"
#include "effects/scene/level_set_file.hpp"
#include "effects/scene/named_choice.hpp"

namespace plume {
namespace {

constexpr std::array<std::string_view, 9> kCommonKeys = {
    "type", "name", "restitution", "friction", "epsilon", "inside", "kill", "velocity", "angular_velocity"};

bool boolean(const JsonNode& node) {
  if (!node.value().is_boolean()) node.fail("expected true or false, got " + node.describe());
  return node.value().get<bool>();
}

Vec3f half_extents(const JsonNode& node) {
  const Vec3f e = node.vec3();
  if ((e.array() < 0.0f).any()) node.fail("expected half extents of at least 0, got a negative one");
  return e;
}

// [ax, ay, az, degrees] about a non-zero axis.
Eigen::Matrix3f rotation(const JsonNode& node) {
  const std::vector<JsonNode> items = node.elements();
  if (items.size() != 4) node.fail("expected [ax, ay, az, degrees]");
  const Vec3f axis(items[0].real(), items[1].real(), items[2].real());
  if (axis == Vec3f::Zero()) node.fail("expected a non-zero rotation axis");
  const float degrees = items[3].real();
  return Eigen::AngleAxisf(degrees * static_cast<float>(M_PI / 180.0), axis.normalized()).toRotationMatrix();
}

// The type's keys beside the common ones.
void allow(const JsonObject& o, std::initializer_list<std::string_view> own) {
  std::vector<std::string_view> keys(kCommonKeys.begin(), kCommonKeys.end());
  keys.insert(keys.end(), own.begin(), own.end());
  o.allow_only(keys);
}

ColliderShape parse_sphere(const JsonObject& o) {
  allow(o, {"centre", "radius"});
  SolidSphere s;
  s.centre = o.get("centre", s.centre, &JsonNode::vec3);
  s.radius = o.get("radius", s.radius, &JsonNode::positive_real);
  return s;
}

ColliderShape parse_box(const JsonObject& o) {
  allow(o, {"centre", "half_extents", "rotation"});
  SolidBox b;
  b.centre = o.get("centre", b.centre, &JsonNode::vec3);
  b.half_extents = o.get("half_extents", b.half_extents, half_extents);
  b.rotation = o.get("rotation", b.rotation, rotation);
  return b;
}

ColliderShape parse_capsule(const JsonObject& o) {
  allow(o, {"a", "b", "radius"});
  SolidCapsule c;
  c.a = o.get("a", c.a, &JsonNode::vec3);
  c.b = o.get("b", c.b, &JsonNode::vec3);
  c.radius = o.get("radius", c.radius, &JsonNode::positive_real);
  return c;
}

// [sx, sz], both positive.
std::array<float, 2> footprint(const JsonNode& node) {
  const std::vector<JsonNode> items = node.elements();
  if (items.size() != 2) node.fail("expected [size_x, size_z]");
  return {items[0].positive_real(), items[1].positive_real()};
}

// The image is found beside the scene file that names it.
ColliderShape parse_height_field(const JsonObject& o) {
  allow(o, {"image", "origin", "size", "height"});
  if (const auto inside = o.find("inside"); inside && boolean(*inside)) {
    inside->fail("a height field cannot be a container");
  }
  HeightField f;
  const JsonNode image_node = o.at("image");
  const std::filesystem::path image = std::filesystem::path(o.node().source()).parent_path() / image_node.string();
  GreyImage grey;
  try {
    grey = read_grey_png(image);
  } catch (const std::runtime_error& e) {
    image_node.fail(std::string("cannot read height field ") + e.what());
  }
  if (grey.width < 2 || grey.height < 2) image_node.fail("a height field needs at least 2 x 2 samples");
  f.columns = grey.width;
  f.rows = grey.height;
  f.grey = std::make_shared<const std::vector<float>>(std::move(grey.levels));
  f.origin = o.get("origin", f.origin, &JsonNode::vec3);
  const std::array<float, 2> size = o.get("size", std::array<float, 2>{f.size_x, f.size_z}, footprint);
  f.size_x = size[0];
  f.size_z = size[1];
  f.height = o.get("height", f.height, &JsonNode::real);
  return f;
}

// The .vdb is found beside the scene file that names it; its grid is read at once.
ColliderShape parse_level_set(const JsonObject& o) {
  allow(o, {"file", "grid"});
  const JsonNode file_node = o.at("file");
  const std::filesystem::path file = std::filesystem::path(o.node().source()).parent_path() / file_node.string();
  const JsonNode grid_node = o.at("grid");
  const std::string grid = grid_node.string();
  try {
    return LevelSet::at_rest(std::make_shared<const LevelSetLattice>(read_level_set(file, grid)));
  } catch (const std::runtime_error& e) {
    file_node.fail(std::string("cannot read level set ") + e.what());
  }
}

using ShapeParser = ColliderShape (*)(const JsonObject&);

constexpr std::array<NamedChoice<ShapeParser>, 5> kShapeTypes = {{
    {"sphere", parse_sphere},
    {"box", parse_box},
    {"capsule", parse_capsule},
    {"heightfield", parse_height_field},
    {"sdf", parse_level_set},
}};

Collider parse_collider(const JsonNode& node) {
  const JsonObject o = node.object();
  const ShapeParser parse = choose(o.at("type"), "collider type", kShapeTypes);
  Collider c;
  c.shape = parse(o);
  c.name = o.get("name", c.name, &JsonNode::string);
  c.restitution = o.get("restitution", c.restitution, &JsonNode::unit_interval_real);
  c.friction = o.get("friction", c.friction, &JsonNode::non_negative_real);
  c.epsilon = o.get("epsilon", c.epsilon, &JsonNode::non_negative_real);
  c.inside = o.get("inside", c.inside, boolean);
  c.kill = o.get("kill", c.kill, boolean);
  c.velocity = o.get("velocity", c.velocity, &JsonNode::vec3);
  c.angular_velocity = o.get("angular_velocity", c.angular_velocity, &JsonNode::vec3);
  return c;
}

}  // namespace

std::vector<Collider> parse_colliders(const JsonNode& array) {
  std::vector<Collider> colliders;
  for (const JsonNode& item : array.elements()) colliders.push_back(parse_collider(item));
  return colliders;
}

}  // namespace plume
