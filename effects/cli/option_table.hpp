#pragma once
// A subcommand's options as a table, and the one loop that reads arguments through it:
// `--name value` or `--name=value` for options that take a value, `--name` alone for flags,
// words that do not start with '-' handed to the subcommand (its scene file), and --help.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"

namespace plume::cli {

template <class Options>
struct OptionSpec {
  std::string_view name;
  bool takes_value;
  void (*apply)(Options& options, std::string_view name, std::string_view value);
};

// Applies `args` to `options` through `table`, each word that is not an option to
// on_operand(options, word). Returns false when --help or -h asks for the usage instead.
// An unknown option is refused with the nearest known name (or --help) as a suggestion.
template <class Options, std::size_t N, class OnOperand>
bool read_options(std::span<const std::string_view> args, const std::array<OptionSpec<Options>, N>& table,
                  Options& options, OnOperand on_operand) {
  std::array<std::string_view, N + 1> names{};
  for (std::size_t i = 0; i < N; ++i) names[i] = table[i].name;
  names.back() = "--help";

  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view arg = args[i];
    if (arg == "--help" || arg == "-h") return false;
    if (arg.size() < 2 || arg[0] != '-') {
      on_operand(options, arg);
      continue;
    }
    const std::size_t equals = arg.find('=');
    const std::string_view name = arg.substr(0, equals);
    const OptionSpec<Options>* option = nullptr;
    for (const OptionSpec<Options>& candidate : table) {
      if (candidate.name == name) option = &candidate;
    }
    if (option == nullptr) {
      throw UsageError("unknown option " + quoted(name) + suggestion(name, names) + " (see plume --help)");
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
  return true;
}

}  // namespace plume::cli
