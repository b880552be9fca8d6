#pragma once
// `plume render [SCENE] [options]`, parsed. Options take their value as the next argument
// or after '=' (--frames 60, --frames=60) and may come before or after the scene file.
// Anything malformed throws UsageError.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "effects/cli/frame_range.hpp"
#include "effects/render/render_quality.hpp"

namespace plume::cli {

// The most frames one render may have, however they are asked for (--frames, --duration,
// the scene's length): a clip longer than a day of frames at 60 fps is a typo, not a clip.
inline constexpr std::uint64_t kMaxRenderFrames = 5'184'000;
// The most motion-blur samples a frame: each costs a draw and 1/N of a frame's steps.
inline constexpr std::uint64_t kMaxMotionBlurSamples = 64;

struct RenderOptions {
  std::optional<std::string> scene;  // none: the built-in showcase
  std::string out = "frames";         // folder the PNG frames go to
  std::optional<std::uint64_t> frames;
  std::optional<double> duration;  // seconds of scene time, instead of frames
  std::optional<double> fps;       // else the scene's
  int width = 1280;
  int height = 720;
  std::optional<std::string> video;          // an MP4 made by ffmpeg
  std::optional<std::string> contact_sheet;  // a PNG grid of evenly spaced frames
  std::optional<int> threads;                // else the scene's
  std::optional<std::uint64_t> seed;         // else the scene's
  bool force = false;                        // overwrite existing frames and files
  bool spring_lines = false;                 // springs drawn as lines over cloth and jello
  std::optional<FrameRange> frame_range;     // only these frames of the clip
  std::optional<std::string> resume;         // a checkpoint at a frame boundary to start from
  std::optional<std::string> checkpoint;     // the state after the last frame rendered
  std::optional<std::string> from_cache;     // a PLY cache folder to draw from, nothing simulated
  RenderQuality quality = RenderQuality::final;  // draft: no float target, no bloom
  int motion_blur = 1;  // samples a frame, each after 1/N of the frame's time, averaged
};

// `args` follow the word "render". Returns nothing for --help.
std::optional<RenderOptions> parse_render_arguments(std::span<const std::string_view> args);

}  // namespace plume::cli
