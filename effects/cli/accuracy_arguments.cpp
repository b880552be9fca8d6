#include "effects/cli/accuracy_arguments.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <vector>

#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"
#include "effects/closest_match.hpp"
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

struct Option {
  std::string_view name;
  void (*apply)(AccuracyOptions& options, std::string_view name, std::string_view value);
};

constexpr std::array<Option, 9> kOptions = {{
    {"--problem", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.problems = problem_names(n, v); }},
    {"--method", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.methods = names(n, v); }},
    {"--dt", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.steps = positive_numbers(n, v); }},
    {"--tol", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.tolerances = positive_numbers(n, v); }},
    {"--t-end", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.t_end = positive_number(n, v); }},
    {"--tableau", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.tableau = file_value(n, v); }},
    {"--csv", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.csv = file_value(n, v); }},
    {"--plot", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.plot = file_value(n, v); }},
    {"--repeats", [](AccuracyOptions& o, std::string_view n, std::string_view v) { o.repeats = repeats_value(n, v); }},
}};

}  // namespace

std::optional<AccuracyOptions> parse_accuracy_arguments(std::span<const std::string_view> args) {
  std::array<std::string_view, kOptions.size() + 1> option_names{};
  for (std::size_t i = 0; i < kOptions.size(); ++i) option_names[i] = kOptions[i].name;
  option_names.back() = "--help";

  AccuracyOptions options;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h") return std::nullopt;
    if (arg.size() < 2 || arg[0] != '-') throw UsageError("accuracy takes no file argument, got " + quoted(arg));
    const std::size_t equals = arg.find('=');
    const std::string_view name = arg.substr(0, equals);
    const Option* option = nullptr;
    for (const Option& candidate : kOptions) {
      if (candidate.name == name) option = &candidate;
    }
    if (option == nullptr) {
      throw UsageError("unknown option " + quoted(name) + suggestion(name, option_names) + " (see plume --help)");
    }
    std::string_view value;
    if (equals != std::string_view::npos) {
      value = arg.substr(equals + 1);
    } else {
      if (i + 1 == args.size()) throw UsageError(std::string(name) + " needs a value");
      value = args[++i];
    }
    option->apply(options, name, value);
  }
  return options;
}

}  // namespace plume::cli
