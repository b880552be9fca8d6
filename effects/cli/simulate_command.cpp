#include "effects/cli/simulate_command.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include <plume/world.hpp>

#include "effects/checkpoint/checkpoint.hpp"
#include "effects/cli/atomic_output_file.hpp"
#include "effects/cli/checkpoint_output.hpp"
#include "effects/cli/csv_dump.hpp"
#include "effects/cli/particle_cache_writer.hpp"
#include "effects/cli/report_format.hpp"
#include "effects/cli/simulation_fault.hpp"
#include "effects/cli/stability_report.hpp"
#include "effects/cli/stop_request.hpp"
#include "effects/scene/text_file.hpp"

namespace plume::cli {
namespace {

// The steps between cached frames: as given, else those of one frame at the scene's rate.
std::uint64_t cache_interval(const SimulateOptions& options, const World& world) {
  if (options.cache_every) return *options.cache_every;
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(1.0 / (world.fps() * world.dt()))));
}

// A stop asked for by a signal, once the checkpoint holds the state: status 4.
[[noreturn]] void stop_at_checkpoint(const std::string& path, const World& world) {
  throw StopCheckpointed("stopped by " + signal_name(stop_signal()) + " at step " + std::to_string(world.steps_taken()) +
                         "; checkpoint \"" + path + "\" holds it (resume with --resume)");
}

// The time of cached frames [0, frames), each `every` steps apart: the world's clock
// accumulates dt step by step, so the times are summed the same way, to the bit.
std::vector<double> frame_times(std::uint64_t frames, std::uint64_t every, double dt) {
  std::vector<double> times;
  times.reserve(frames);
  double t = 0.0;
  for (std::uint64_t step = 0; times.size() < frames; ++step) {
    if (step % every == 0) times.push_back(t);
    t += dt;
  }
  return times;
}

// Milliseconds per step of `seconds` spent over `steps` steps.
double per_step_ms(double seconds, std::size_t steps) {
  return steps == 0 ? 0.0 : 1e3 * seconds / static_cast<double>(steps);
}

void print_summary(std::FILE* out, const SimulateOptions& options, const World& world, double wall_seconds) {
  std::size_t particles = 0;
  std::string listing;
  for (std::size_t slot = 0; slot < world.slot_count(); ++slot) {
    const EffectStats effect = world.slot_stats(slot);
    particles += effect.alive;
    listing += (listing.empty() ? " (" : ", ") + std::string(effect.name) + ": " + std::to_string(effect.alive);
  }
  if (!listing.empty()) listing += ")";
  std::fprintf(out, "scene      %s\n", options.scene.c_str());
  std::fprintf(out, "effects    %zu%s\n", world.slot_count(), listing.c_str());
  std::fprintf(out, "particles  %zu\n", particles);
  std::fprintf(out, "steps      %zu of %.6g s, %s\n", world.steps_taken(), world.dt(),
               std::string(world.integrator()).c_str());
  std::fprintf(out, "simulated  %.6g s\n", world.time());
  std::fprintf(out, "wall       %.3f s on %d threads", wall_seconds, world.threads());
  if (wall_seconds > 0.0) std::fprintf(out, ", %.0f steps/s", static_cast<double>(world.steps_taken()) / wall_seconds);
  std::fprintf(out, "\n");
  if (!world.faults().empty()) {
    std::size_t removed = 0;
    for (const NumericalFault& fault : world.faults()) removed += fault.removed;
    std::fprintf(out, "guard      removed %zu particles in %zu steps; the first: %s\n", removed, world.faults().size(),
                 describe(world.faults().front()).c_str());
  }
  if (world.slot_count() == 0) return;

  const std::size_t steps = world.steps_taken();
  std::fprintf(out, "\n%-16s %-10s %9s %9s %9s %10s %8s %8s %9s %8s %8s %8s\n", "effect", "type", "live", "peak",
               "dropped", "memory", "emit", "forces", "integrate", "collide", "age", "compact");
  for (std::size_t slot = 0; slot < world.slot_count(); ++slot) {
    const EffectStats effect = world.slot_stats(slot);
    const PhaseTimings& t = effect.timings;
    std::fprintf(out, "%-16s %-10s %9zu %9zu %9llu %10s %8.3f %8.3f %9.3f %8.3f %8.3f %8.3f\n",
                 std::string(effect.name).c_str(), std::string(effect.type).c_str(), effect.alive, effect.peak_alive,
                 static_cast<unsigned long long>(effect.overflowed), megabytes(effect.bytes).c_str(),
                 per_step_ms(t.emit, steps), per_step_ms(t.forces, steps),
                 per_step_ms(t.integrate, steps), per_step_ms(t.collide, steps), per_step_ms(t.age, steps),
                 per_step_ms(t.compact, steps));
  }
  std::fprintf(out,
               "phases in ms per step; forces, integrate, collide and age summed over threads; dropped: spawns\n"
               "that found the pool full (the newcomers are dropped, the living kept)\n");
}

}  // namespace

void simulate(const SimulateOptions& options, std::FILE* out) {
  Scene scene = load_scene(options.scene);
  const std::uint64_t scene_steps = scene.steps();
  const std::uint64_t seed = scene.seed();
  if (options.dt) scene.set_dt(*options.dt);
  if (options.integrator) scene.set_integrator(name(*options.integrator));
  // Phases are timed only for the summary: their clock reads cost a little.
  const bool summary = !options.hash && !options.dump && !options.cache;
  const WorldOptions world_options{.threads = options.threads.value_or(scene.threads()), .measure_phases = summary};

  // Opened before the world is built, so a bad output path fails before any work.
  std::optional<AtomicOutputFile> dump_file;
  if (options.dump) {
    AtomicOutputFile::remove_abandoned_temporaries(*options.dump);
    dump_file.emplace(*options.dump);
  }
  if (options.checkpoint) {
    AtomicOutputFile::remove_abandoned_temporaries(*options.checkpoint);
    AtomicOutputFile probe(*options.checkpoint);
  }

  // The program owns the process, so it lets the arena have every thread asked for, even
  // beyond the core count (oversubscribed, but as requested and without TBB's warning).
  const tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism,
                                         static_cast<std::size_t>(std::max(world_options.threads,
                                                                           tbb::info::default_concurrency())));
  World world(std::move(scene), world_options);
  std::uint64_t state_fingerprint = 0;
  if (options.checkpoint || options.resume || options.cache) {
    state_fingerprint = run_fingerprint(read_text_file(options.scene, "scene"), world, seed);
  }
  if (options.resume) restore_checkpoint(world, *options.resume, state_fingerprint);
  // Resumed, --steps counts the steps still to run; by default the run goes to the scene's end.
  const std::uint64_t steps =
      options.steps.value_or(scene_steps - std::min<std::uint64_t>(scene_steps, world.steps_taken()));
  std::optional<CsvDump> dump;
  if (dump_file) dump.emplace(dump_file->stream(), *options.dump);
  const std::uint64_t every = options.dump_every.value_or(0);
  if (dump && every != 0) dump->write_state(world);
  const std::uint64_t cache_every = cache_interval(options, world);
  std::optional<ParticleCacheWriter> cache;
  if (options.cache) {
    cache.emplace(*options.cache, options.cache_format.value_or(CacheFormat::vdb), cache_every, state_fingerprint);
  }
  if (cache && options.resume) {
    cache->resume(world, frame_times((world.steps_taken() + cache_every - 1) / cache_every, cache_every, world.dt()));
  }
  if (cache && world.steps_taken() % cache_every == 0) cache->write(world, world.steps_taken() / cache_every);
  std::optional<StabilityReport> report;
  if (options.report_every) {
    report.emplace(out, world);
    report->write(world);
  }

  const auto start = std::chrono::steady_clock::now();
  std::size_t faults_seen = 0;
  const std::uint64_t checkpoint_every = options.checkpoint_every.value_or(0);
  for (std::uint64_t i = 0; i < steps; ++i) {
    if (options.checkpoint && stop_signal() != 0) {
      write_checkpoint(*options.checkpoint, world, state_fingerprint);
      stop_at_checkpoint(*options.checkpoint, world);
    }
    stop_if_requested();
    world.step();
    stop_on_fault(world, faults_seen);
    if (dump && every != 0 && world.steps_taken() % every == 0) dump->write_state(world);
    if (cache && world.steps_taken() % cache_every == 0) cache->write(world, world.steps_taken() / cache_every);
    if (report && world.steps_taken() % *options.report_every == 0) report->write(world);
    if (checkpoint_every != 0 && world.steps_taken() % checkpoint_every == 0 && i + 1 < steps) {
      write_checkpoint(*options.checkpoint, world, state_fingerprint);
    }
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  if (report) report->finish(world);

  // The final state, unless the last periodic snapshot was it.
  if (dump && (every == 0 || world.steps_taken() % every != 0)) dump->write_state(world);
  if (options.checkpoint) {
    write_checkpoint(*options.checkpoint, world, state_fingerprint);
    if (stop_signal() != 0) stop_at_checkpoint(*options.checkpoint, world);
  }
  stop_if_requested();
  if (dump_file) dump_file->commit();

  if (options.hash) std::fprintf(out, "state-hash: %s\n", world.state_hash().c_str());
  if (summary) print_summary(out, options, world, wall.count());
}

}  // namespace plume::cli
