#pragma once
// How many frames a clip of a given length has: `plume render`'s default, and what
// `plume check` reports, so a render farm can split the clip before rendering it.
#include <cmath>

namespace plume::cli {

// A length that is a whole number of steps computes as a whisker more (12 s at 30 fps is
// 360.00000000000006 frames); rounding that up would add a frame. A double, since an
// absurd length may exceed every integer: callers bound it before converting.
inline double clip_frames(double seconds, double fps) {
  constexpr double kFrameTolerance = 1e-9;
  return std::ceil(seconds * fps - kFrameTolerance);
}

}  // namespace plume::cli
