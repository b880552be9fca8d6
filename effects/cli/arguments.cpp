#include "effects/cli/arguments.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

#include <plume/world_options.hpp>

#include "effects/cli/option_table.hpp"
#include "effects/cli/option_values.hpp"
#include "effects/cli/usage_error.hpp"

namespace plume::cli {
namespace {

double seconds_value(std::string_view option, std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  // from_chars reads "inf" and "nan" too: neither is a step size.
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || !(value > 0.0)) {
    throw UsageError(std::string(option) + ": expected a positive number of seconds, got " + quoted(text));
  }
  return value;
}

Integrator integrator_value(std::string_view /*option*/, std::string_view text) {
  const auto method = parse_integrator(text);
  if (!method) throw UsageError("unknown integrator " + quoted(text) + " (valid: " + integrator_names() + ")");
  return *method;
}

using Option = OptionSpec<SimulateOptions>;

constexpr std::array<Option, 14> kSimulateOptions = {{
    {"--steps", true, [](SimulateOptions& o, std::string_view n, std::string_view v) { o.steps = unsigned_value(n, v); }},
    {"--threads", true, [](SimulateOptions& o, std::string_view n, std::string_view v) { o.threads = threads_value(n, v); }},
    {"--integrator", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.integrator = integrator_value(n, v); }},
    {"--dt", true, [](SimulateOptions& o, std::string_view n, std::string_view v) { o.dt = seconds_value(n, v); }},
    {"--hash", false, [](SimulateOptions& o, std::string_view, std::string_view) { o.hash = true; }},
    {"--dump", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) {
       if (v.empty()) throw UsageError(std::string(n) + ": expected a file name");
       o.dump = std::string(v);
     }},
    {"--dump-every", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.dump_every = positive_value(n, v); }},
    {"--report-every", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.report_every = positive_value(n, v); }},
    {"--cache", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) {
       if (v.empty()) throw UsageError(std::string(n) + ": expected a folder");
       o.cache = std::string(v);
     }},
    {"--cache-format", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) {
       const auto format = parse_cache_format(v);
       if (!format) throw UsageError(std::string(n) + ": expected vdb, ply or vtk, got " + quoted(v));
       o.cache_format = *format;
     }},
    {"--cache-every", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.cache_every = positive_value(n, v); }},
    {"--checkpoint", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.checkpoint = file_value(n, v); }},
    {"--checkpoint-every", true,
     [](SimulateOptions& o, std::string_view n, std::string_view v) { o.checkpoint_every = positive_value(n, v); }},
    {"--resume", true, [](SimulateOptions& o, std::string_view n, std::string_view v) { o.resume = file_value(n, v); }},
}};

Command parse_simulate(std::span<const std::string_view> args) {
  SimulateOptions options;
  bool have_scene = false;
  const bool read = read_options(args, kSimulateOptions, options, [&](SimulateOptions& o, std::string_view word) {
    if (have_scene) throw UsageError("simulate takes one scene file, got a second: " + quoted(word));
    o.scene = std::string(word);
    have_scene = true;
  });
  if (!read) return HelpRequest{};
  if (!have_scene) throw UsageError("simulate needs a scene file (see plume --help)");
  if (options.dump_every && !options.dump) throw UsageError("--dump-every needs --dump FILE.csv");
  if (options.cache_every && !options.cache) throw UsageError("--cache-every needs --cache DIR");
  if (options.cache_format && !options.cache) throw UsageError("--cache-format needs --cache DIR");
  if (options.checkpoint_every && !options.checkpoint) throw UsageError("--checkpoint-every needs --checkpoint FILE");
  return options;
}

Command parse_check(std::span<const std::string_view> args) {
  CheckOptions options;
  for (const std::string_view arg : args) {
    if (arg == "--help" || arg == "-h") return HelpRequest{};
    if (arg.size() >= 2 && arg[0] == '-') throw UsageError("check takes no options, got " + quoted(arg));
    if (!options.scene.empty()) throw UsageError("check takes one scene file, got a second: " + quoted(arg));
    options.scene = std::string(arg);
  }
  if (options.scene.empty()) throw UsageError("check needs a scene file (see plume --help)");
  return options;
}

}  // namespace

Command parse_arguments(std::span<const std::string_view> args) {
  if (args.empty()) throw UsageError("no command given (see plume --help)");
  const std::string_view command = args[0];
  if (command == "help" || command == "--help" || command == "-h") return HelpRequest{};
  if (command == "--version") return VersionRequest{};
  if (command == "simulate") return parse_simulate(args.subspan(1));
  if (command == "check") return parse_check(args.subspan(1));
  if (command == "render") {
    if (auto options = parse_render_arguments(args.subspan(1))) return *std::move(options);
    return HelpRequest{};
  }
  if (command == "accuracy") {
    if (auto options = parse_accuracy_arguments(args.subspan(1))) return *std::move(options);
    return HelpRequest{};
  }
  if (command == "effects") {
    if (args.size() > 1) throw UsageError("effects takes no arguments, got " + quoted(args[1]));
    return EffectsRequest{};
  }
  constexpr std::array<std::string_view, 8> kCommands = {"simulate", "check", "effects", "accuracy", "render",
                                                         "help",     "--help", "--version"};
  throw UsageError("unknown command " + quoted(command) + suggestion(command, kCommands) + " (see plume --help)");
}

}  // namespace plume::cli
