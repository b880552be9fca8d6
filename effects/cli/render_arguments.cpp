#include "effects/cli/render_arguments.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include <plume/world_options.hpp>

#include "effects/cli/option_table.hpp"
#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"
#include "effects/render/gl_context.hpp"

namespace plume::cli {
namespace {

std::uint64_t frames_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value || *value == 0 || *value > kMaxRenderFrames) {
    throw UsageError(std::string(option) + ": expected a whole number of frames from 1 to " +
                     std::to_string(kMaxRenderFrames) + ", got " + quoted(text));
  }
  return *value;
}

// "WxH", each side in [1, kMaxImageSide].
void size_value(RenderOptions& o, std::string_view option, std::string_view text) {
  const std::size_t x = text.find('x');
  const auto w = to_unsigned(text.substr(0, x));
  const auto h = x == std::string_view::npos ? std::nullopt : to_unsigned(text.substr(x + 1));
  const auto limit = static_cast<std::uint64_t>(kMaxImageSide);
  if (!w || !h || *w == 0 || *h == 0 || *w > limit || *h > limit) {
    throw UsageError(std::string(option) + ": expected WIDTHxHEIGHT, each from 1 to " + std::to_string(kMaxImageSide) +
                     " pixels, got " + quoted(text));
  }
  o.width = static_cast<int>(*w);
  o.height = static_cast<int>(*h);
}

RenderQuality quality_value(std::string_view option, std::string_view text) {
  if (text == "draft") return RenderQuality::draft;
  if (text == "final") return RenderQuality::final;
  throw UsageError(std::string(option) + ": expected draft or final, got " + quoted(text));
}

int motion_blur_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value || *value == 0 || *value > kMaxMotionBlurSamples) {
    throw UsageError(std::string(option) + ": expected a whole number of samples from 1 to " +
                     std::to_string(kMaxMotionBlurSamples) + ", got " + quoted(text));
  }
  return static_cast<int>(*value);
}

using Option = OptionSpec<RenderOptions>;

constexpr std::array<Option, 17> kOptions = {{
    {"--out", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.out = file_value(n, v); }},
    {"--frames", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.frames = frames_value(n, v); }},
    {"--duration", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.duration = positive_number(n, v); }},
    {"--fps", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.fps = positive_number(n, v); }},
    {"--size", true, [](RenderOptions& o, std::string_view n, std::string_view v) { size_value(o, n, v); }},
    {"--video", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.video = file_value(n, v); }},
    {"--contact-sheet", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.contact_sheet = file_value(n, v); }},
    {"--threads", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.threads = threads_value(n, v); }},
    {"--seed", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) {
       const auto seed = to_unsigned(v);
       if (!seed) throw UsageError(std::string(n) + ": expected a non-negative integer, got " + quoted(v));
       o.seed = *seed;
     }},
    {"--force", false, [](RenderOptions& o, std::string_view, std::string_view) { o.force = true; }},
    {"--springs", false, [](RenderOptions& o, std::string_view, std::string_view) { o.spring_lines = true; }},
    {"--frame-range", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.frame_range = parse_frame_range(n, v); }},
    {"--resume", true, [](RenderOptions& o, std::string_view n, std::string_view v) { o.resume = file_value(n, v); }},
    {"--checkpoint", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.checkpoint = file_value(n, v); }},
    {"--from-cache", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.from_cache = file_value(n, v); }},
    {"--quality", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.quality = quality_value(n, v); }},
    {"--motion-blur", true,
     [](RenderOptions& o, std::string_view n, std::string_view v) { o.motion_blur = motion_blur_value(n, v); }},
}};

}  // namespace

std::optional<RenderOptions> parse_render_arguments(std::span<const std::string_view> args) {
  RenderOptions options;
  const bool read = read_options(args, kOptions, options, [](RenderOptions& o, std::string_view word) {
    if (o.scene) throw UsageError("render takes one scene file, got a second: " + quoted(word));
    o.scene = std::string(word);
  });
  if (!read) return std::nullopt;
  if (options.frames && options.duration) throw UsageError("give --frames or --duration, not both");
  if (options.frame_range && (options.video || options.contact_sheet)) {
    throw UsageError("--frame-range renders PNG frames only: --video and --contact-sheet need the whole clip");
  }
  if (options.from_cache && (options.resume || options.checkpoint)) {
    throw UsageError("--from-cache simulates nothing: it takes no --resume or --checkpoint");
  }
  if (options.from_cache && options.motion_blur > 1) {
    throw UsageError("--motion-blur samples the simulation within each frame; a cache holds whole frames only");
  }
  return options;
}

}  // namespace plume::cli
