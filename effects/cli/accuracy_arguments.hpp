#pragma once
// `plume accuracy [options]`, parsed. Options take their value as the next argument or
// after '=' (--dt 0.1,0.05 or --dt=0.1,0.05); lists are comma-separated. Anything malformed
// throws UsageError.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace plume::cli {

struct AccuracyOptions {
  std::vector<std::string> problems;  // empty: every reference problem
  std::vector<std::string> methods;   // empty: every method (and the --tableau ones)
  std::vector<double> steps;          // empty: the study's default step sizes
  std::vector<double> tolerances;     // empty: the study's default tolerances
  std::optional<double> t_end;        // else each problem's own end
  std::optional<std::string> tableau;  // a Butcher tableau file, added as a method
  std::optional<std::string> csv;
  std::optional<std::string> plot;
  int repeats = 5;
};

// `args` follow the word "accuracy". Returns nothing for --help.
std::optional<AccuracyOptions> parse_accuracy_arguments(std::span<const std::string_view> args);

}  // namespace plume::cli
