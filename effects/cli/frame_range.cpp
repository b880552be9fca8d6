#include "effects/cli/frame_range.hpp"

#include <optional>
#include <string>

#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"

namespace plume::cli {

FrameRange parse_frame_range(std::string_view option, std::string_view text) {
  const auto refuse = [&](const std::string& why) {
    throw UsageError(std::string(option) + ": " + why + ", got " + quoted(text));
  };
  const std::size_t by = text.find('x');
  const std::string_view span = text.substr(0, by);
  const std::size_t dash = span.find('-');
  const auto first = to_unsigned(span.substr(0, dash));
  const auto last = dash == std::string_view::npos ? first : to_unsigned(span.substr(dash + 1));
  const auto step = by == std::string_view::npos ? std::optional<std::uint64_t>(1) : to_unsigned(text.substr(by + 1));
  if (!first || !last || !step) refuse("expected frames A-B, A-BxS or A (whole numbers, frame 0 first)");
  if (*last < *first) refuse("the last frame comes before the first");
  if (*step == 0) refuse("the stride S of A-BxS must be at least 1");
  return FrameRange{.first = *first, .last = *last, .step = *step};
}

}  // namespace plume::cli
