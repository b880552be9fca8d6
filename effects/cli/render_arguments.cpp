#include "effects/cli/render_arguments.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"
#include "effects/closest_match.hpp"
#include "effects/render/gl_context.hpp"
#include "effects/world_options.hpp"

namespace plume::cli {
namespace {

// A clip longer than a day of frames at 60 fps is a typo, not a clip.
constexpr std::uint64_t kMaxFrames = 5'184'000;

std::uint64_t frames_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value || *value == 0 || *value > kMaxFrames) {
    throw UsageError(std::string(option) + ": expected a whole number of frames from 1 to " +
                     std::to_string(kMaxFrames) + ", got " + quoted(text));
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

struct Option {
  std::string_view name;
  bool takes_value;
  void (*apply)(RenderOptions& options, std::string_view name, std::string_view value);
};

constexpr std::array<Option, 10> kOptions = {{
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
}};

}  // namespace

std::optional<RenderOptions> parse_render_arguments(std::span<const std::string_view> args) {
  std::array<std::string_view, kOptions.size() + 1> option_names{};
  for (std::size_t i = 0; i < kOptions.size(); ++i) option_names[i] = kOptions[i].name;
  option_names.back() = "--help";

  RenderOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h") return std::nullopt;
    if (arg.size() < 2 || arg[0] != '-') {
      if (options.scene) throw UsageError("render takes one scene file, got a second: " + quoted(arg));
      options.scene = std::string(arg);
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string_view name = arg.substr(0, equals);
    const Option* option = nullptr;
    for (const Option& candidate : kOptions) {
      if (candidate.name == name) option = &candidate;
    }
    if (option == nullptr) {
      const auto match = closest_match(name, std::span<const std::string_view>(option_names));
      throw UsageError("unknown option " + quoted(name) + (match ? " (did you mean " + quoted(*match) + "?)" : "") +
                       " (see plume --help)");
    }
    std::string_view value;
    if (equals != std::string_view::npos) {
      if (!option->takes_value) throw UsageError(std::string(name) + " takes no value");
      value = arg.substr(equals + 1);
    } else if (option->takes_value) {
      if (i + 1 == args.size()) throw UsageError(std::string(name) + " needs a value");
      value = args[++i];
    }
    option->apply(options, name, value);
  }
  if (options.frames && options.duration) throw UsageError("give --frames or --duration, not both");
  return options;
}

}  // namespace plume::cli
