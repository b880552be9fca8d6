#include "effects/cli/option_values.hpp"

#include <charconv>
#include <cmath>

#include <plume/world_options.hpp>

#include "effects/cli/usage_error.hpp"
#include "effects/scene/closest_match.hpp"

namespace plume::cli {

std::string quoted(std::string_view text) {
  std::string out = "\"";
  out += text;
  out += '"';
  return out;
}

std::string suggestion(std::string_view word, std::span<const std::string_view> candidates) {
  const auto match = closest_match(word, candidates);
  return match ? " (did you mean " + quoted(*match) + "?)" : "";
}

std::optional<std::uint64_t> to_unsigned(std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::uint64_t unsigned_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value) throw UsageError(std::string(option) + ": expected a non-negative integer, got " + quoted(text));
  return *value;
}

std::uint64_t positive_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value || *value == 0) throw UsageError(std::string(option) + ": expected a positive integer, got " + quoted(text));
  return *value;
}

double positive_number(std::string_view option, std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || !(value > 0.0)) {
    throw UsageError(std::string(option) + ": expected a positive number, got " + quoted(text));
  }
  return value;
}

int threads_value(std::string_view option, std::string_view text) {
  const auto value = to_unsigned(text);
  if (!value || *value > static_cast<std::uint64_t>(kMaxThreads)) {
    throw UsageError(std::string(option) + ": expected a thread count from 0 (all cores) to " +
                     std::to_string(kMaxThreads) + ", got " + quoted(text));
  }
  return static_cast<int>(*value);
}

std::string file_value(std::string_view option, std::string_view text) {
  if (text.empty()) throw UsageError(std::string(option) + ": expected a file name");
  return std::string(text);
}

}  // namespace plume::cli
