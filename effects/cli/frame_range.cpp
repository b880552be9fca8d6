#include "effects/cli/frame_range.hpp"

#include <optional>
#include <string>

#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"

namespace plume::cli {

FrameRange parse_frame_range(std::string_view option, std::string_view text) {
  const auto refuse = [&](const std::string& what) {
    throw UsageError(std::string(option) + ": " + what + ", got " + quoted(text));
  };
  // A-B, then xS if given.
  const std::size_t dash = text.find('-');
  if (dash == std::string_view::npos) refuse("expected frames A-B or A-BxS (A to B, every S-th)");
  const std::string_view rest = text.substr(dash + 1);
  const std::size_t times = rest.find('x');
  const std::optional<std::uint64_t> first = to_unsigned(text.substr(0, dash));
  const std::optional<std::uint64_t> last = to_unsigned(rest.substr(0, times));
  std::optional<std::uint64_t> every = 1;
  if (times != std::string_view::npos) every = to_unsigned(rest.substr(times + 1));
  if (!first || !last || !every) refuse("expected frames A-B or A-BxS (A to B, every S-th)");
  if (*last < *first) refuse("the last frame comes before the first");
  if (*every == 0) refuse("a step of 0 frames");
  return {*first, *last, *every};
}

}  // namespace plume::cli
