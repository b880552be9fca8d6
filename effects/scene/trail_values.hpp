#pragma once
// The "trail" key of an effect: {"length": points, "width": m, "fade": exponent}, each
// optional but for length (include/plume/trail_look.hpp).
#include <nlohmann/json.hpp>

#include <cstdint>

#include <plume/trail_look.hpp>

#include "effects/scene/json_reader.hpp"

namespace plume {

// The most points a trail may have: each one costs every trailed particle two ribbon
// vertices a frame and three floats of history.
inline constexpr std::uint32_t kMaxTrailLength = 64;

// The points a trail is drawn with: a host's longer one is cut to kMaxTrailLength.
constexpr std::uint32_t trail_points(const TrailLook& trail) noexcept {
  return trail.length < kMaxTrailLength ? trail.length : kMaxTrailLength;
}

TrailLook trail_look(const JsonNode& node);  // length 0 (none) or 2 to kMaxTrailLength
nlohmann::ordered_json to_json_value(const TrailLook& trail);

}  // namespace plume
