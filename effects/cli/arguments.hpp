#pragma once
// The plume command line, parsed into the command it asks for. Options take their value
// as the next argument or after '=' (--steps 100, --steps=100) and may come before or
// after the scene file. Anything malformed throws UsageError.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "core/integrator.hpp"
#include "effects/cache/cache_format.hpp"
#include "effects/cli/accuracy_arguments.hpp"
#include "effects/cli/render_arguments.hpp"

namespace plume::cli {

struct HelpRequest {};
struct VersionRequest {};

// plume simulate SCENE [options]; each option given overrides the scene.
struct SimulateOptions {
  std::string scene;
  std::optional<std::uint64_t> steps;
  std::optional<int> threads;
  std::optional<Integrator> integrator;
  std::optional<double> dt;
  bool hash = false;
  std::optional<std::string> dump;        // CSV file
  std::optional<std::uint64_t> dump_every;  // with dump: every K steps, and the last
  std::optional<std::uint64_t> report_every;  // print stretch, energy and finiteness every K steps
  std::optional<std::string> cache;           // folder of per-frame particle caches
  std::optional<CacheFormat> cache_format;   // with cache: vdb (the default), ply or vtk
  std::optional<std::uint64_t> cache_every;   // with cache: every K steps (default: one frame's steps)
  std::optional<std::string> checkpoint;       // the state after the run (and on a stop)
  std::optional<std::uint64_t> checkpoint_every;  // with checkpoint: rewritten every K steps too
  std::optional<std::string> resume;           // a checkpoint to continue from
};

// plume effects: the presets and their parameters.
struct EffectsRequest {};

// plume check SCENE: validate a scene and say what it would simulate.
struct CheckOptions {
  std::string scene;
};

using Command = std::variant<HelpRequest, VersionRequest, SimulateOptions, EffectsRequest, CheckOptions, AccuracyOptions,
                             RenderOptions>;

// `args` are the program's arguments after its name.
Command parse_arguments(std::span<const std::string_view> args);

}  // namespace plume::cli
