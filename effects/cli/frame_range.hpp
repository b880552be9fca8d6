#pragma once
// A render farm's frame spec, as schedulers and farm managers hand it to a job: "A-B" for
// frames A to B inclusive, "A-BxS" for every S-th frame from A up to B, "A" for one frame.
// Frames are numbered as the files are named: frame_0000.png is frame 0.
#include <cstdint>
#include <string_view>

namespace plume::cli {

struct FrameRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;  // inclusive; need not be on the stride
  std::uint64_t step = 1;

  [[nodiscard]] bool contains(std::uint64_t frame) const noexcept {
    return frame >= first && frame <= last && (frame - first) % step == 0;
  }
  // Frames in the range: first, first + step, ... up to last.
  [[nodiscard]] std::uint64_t count() const noexcept { return (last - first) / step + 1; }
};

// Reads "A", "A-B" or "A-BxS" whole; anything else, B < A or S = 0 throws UsageError
// naming `option`.
FrameRange parse_frame_range(std::string_view option, std::string_view text);

}  // namespace plume::cli
