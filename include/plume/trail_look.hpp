#pragma once
// A trail: a ribbon through the last positions of each particle, one sampled per frame,
// facing the camera, narrowing and fading from the particle back to the oldest point.
#include <cstdint>

namespace plume {

struct TrailLook {
  std::uint32_t length = 0;  // points, the particle's own included, so length - 1 frames back; 0: none
  float width = 0.05f;       // m, at the particle; it narrows linearly to 0 at the far end
  float fade = 1.0f;         // alpha falls as (1 - t)^fade along the trail, t from 0 to 1
};

}  // namespace plume
