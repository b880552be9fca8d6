#include "effects/cli/accuracy_arguments.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "effects/cli/option_table.hpp"
#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"
#include "systems/reference/reference_problems.hpp"

namespace plume::cli {
namespace {

constexpr int kMaxRepeats = 1000;

// "a,b,c" as its items; an empty item is an error.
std::vector<std::string_view> items(std::string_view option, std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(start, comma == std::string_view::npos ? comma : comma - start);
    if (item.empty()) throw UsageError(std::string(option) + ": expected a comma-separated list, got " + quoted(text));
    out.push_back(item);
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

std::vector<double> positive_numbers(std::string_view option, std::string_view text) {
  std::vector<double> out;
  for (std::string_view item : items(option, text)) out.push_back(positive_number(option, item));
  return out;
}

// The names in `text`, or none for "all".
std::vector<std::string> names(std::string_view option, std::string_view text) {
  std::vector<std::string> out;
  if (text == "all") return out;
  for (std::string_view item : items(option, text)) out.emplace_back(item);
  return out;
}

std::vector<std::string> problem_names(std::string_view option, std::string_view text) {
  std::vector<std::string_view> known;
  std::string valid;
  for (const ReferenceProblem& p : reference_problems()) {
    known.push_back(p.name);
    if (!valid.empty()) valid += ", ";
    valid += p.name;
  }
  std::vector<std::string> out = names(option, text);
  for (const std::string& name : out) {
    if (find_reference_problem(name) == nullptr) {
      throw UsageError("unknown problem " + quoted(name) + suggestion(name, known) + " (valid: all, " + valid + ")");
    }
  }
  return out;
}

int repeats_value(std::string_view option, std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 1 || value > kMaxRepeats) {
    throw UsageError(std::string(option) + ": expected a whole number from 1 to " + std::to_string(kMaxRepeats) +
                     ", got " + quoted(text));
  }
  return value;
}

using Option = OptionSpec<AccuracyOptions>;

constexpr std::array<Option, 9> kOptions = {{
    {"--problem", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.problems = problem_names(n, v); }},
    {"--method", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.methods = names(n, v); }},
    {"--dt", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.steps = positive_numbers(n, v); }},
    {"--tol", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.tolerances = positive_numbers(n, v); }},
    {"--t-end", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.t_end = positive_number(n, v); }},
    {"--tableau", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.tableau = file_value(n, v); }},
    {"--csv", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.csv = file_value(n, v); }},
    {"--plot", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.plot = file_value(n, v); }},
    {"--repeats", true, [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.repeats = repeats_value(n, v); }},
}};

}  // namespace

std::optional<AccuracyOptions> parse_accuracy_arguments(std::span<const std::string_view> args) {
  AccuracyOptions options;
  const bool read = read_options(args, kOptions, options, [](AccuracyOptions&, std::string_view word) {
    throw UsageError("accuracy takes no file argument, got " + quoted(word));
  });
  if (!read) return std::nullopt;
  return options;
}

}  // namespace plume::cli
