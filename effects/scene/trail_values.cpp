#include "effects/scene/trail_values.hpp"

#include <string>

#include "effects/scene/parameter_values.hpp"

namespace plume {

TrailLook trail_look(const JsonNode& node) {
  const JsonObject o = node.object({"length", "width", "fade"});
  const JsonNode length = o.at("length");
  const std::uint64_t points = length.unsigned_integer();
  if (points == 1 || points > kMaxTrailLength) {
    length.fail("expected 0 (no trail) or 2 to " + std::to_string(kMaxTrailLength) + " points, got " +
                length.describe());
  }
  TrailLook trail;
  trail.length = static_cast<std::uint32_t>(points);
  trail.width = o.get("width", trail.width, &JsonNode::positive_real);
  trail.fade = o.get("fade", trail.fade, &JsonNode::non_negative_real);
  return trail;
}

nlohmann::ordered_json to_json_value(const TrailLook& trail) {
  nlohmann::ordered_json o;
  o["length"] = to_json_value(trail.length);
  o["width"] = to_json_value(trail.width);
  o["fade"] = to_json_value(trail.fade);
  return o;
}

}  // namespace plume
