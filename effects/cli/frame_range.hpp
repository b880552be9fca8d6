#pragma once
// `--frame-range A-B` or `A-BxS`, as render farms hand out frames: frames A to B of the
// clip, both included, every S-th from A (S = 1 unless given).
#include <cstdint>
#include <string_view>

namespace plume::cli {

struct FrameRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t every = 1;

  [[nodiscard]] bool contains(std::uint64_t frame) const noexcept {
    return frame >= first && frame <= last && (frame - first) % every == 0;
  }
};

// Throws UsageError naming `option` for anything but A-B or A-BxS with A <= B and S >= 1.
FrameRange parse_frame_range(std::string_view option, std::string_view text);

}  // namespace plume::cli
