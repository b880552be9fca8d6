#include "effects/cli/render_command.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <plume/world.hpp>

#include "effects/cache/cache_error.hpp"
#include "effects/checkpoint/checkpoint.hpp"
#include "effects/cli/atomic_output_file.hpp"
#include "effects/cli/cached_frames.hpp"
#include "effects/cli/clip_length.hpp"
#include "effects/cli/checkpoint_output.hpp"
#include "effects/cli/render_progress.hpp"
#include "effects/cli/simulation_fault.hpp"
#include "effects/cli/staging_folder.hpp"
#include "effects/cli/stop_request.hpp"
#include "effects/cli/usage_error.hpp"
#include "effects/render/contact_sheet.hpp"
#include "effects/render/frame_pipeline.hpp"
#include "effects/render/png_file.hpp"
#include "effects/render/render_scene.hpp"
#include "effects/render/renderer.hpp"
#include "effects/render/video_encoder.hpp"
#include "effects/scene/scene_data.hpp"
#include "effects/scene/showcase_scene.hpp"
#include "effects/scene/text_file.hpp"
#include "effects/world/step_clock.hpp"

namespace plume::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The frames to render; a length beyond kMaxRenderFrames is refused (UsageError) before
// any work, and before the count is converted, since a double may exceed every integer.
std::uint64_t frame_count(const RenderOptions& options, const Scene& scene, double fps) {
  if (options.frames) return *options.frames;
  const double seconds = options.duration ? *options.duration : static_cast<double>(scene.steps()) * scene.dt();
  const double frames = clip_frames(seconds, fps);
  if (!(frames <= static_cast<double>(kMaxRenderFrames))) {
    char length[96];
    std::snprintf(length, sizeof length, "%.6g s at %.6g fps is %.6g frames", seconds, fps, frames);
    throw UsageError(std::string(length) + ", beyond the limit of " + std::to_string(kMaxRenderFrames) +
                     " frames (a day at 60 fps)");
  }
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(frames));
}

// out/frame_0000.png: at least four digits, more for clips of 10,000 frames or longer.
class FrameNames {
 public:
  FrameNames(fs::path folder, std::uint64_t frames) : folder_(std::move(folder)) {
    for (std::uint64_t n = frames - 1; n >= 10; n /= 10) ++digits_;
    digits_ = std::max(digits_, 4);
  }
  [[nodiscard]] std::string file_name(std::uint64_t frame) const {
    std::string number = std::to_string(frame);
    number.insert(0, static_cast<std::size_t>(std::max(0, digits_ - static_cast<int>(number.size()))), '0');
    return "frame_" + number + ".png";
  }
  [[nodiscard]] fs::path operator()(std::uint64_t frame) const { return folder_ / file_name(frame); }

 private:
  fs::path folder_;
  int digits_ = 1;
};

void refuse_existing(const fs::path& path, bool force) {
  std::error_code error;
  if (!force && fs::exists(path, error)) {
    throw UsageError("\"" + path.string() + "\" exists: not overwritten without --force");
  }
  if (fs::is_directory(path, error)) throw UsageError("\"" + path.string() + "\" is a folder, not a file");
}

void prepare_folder(const fs::path& folder) {
  std::error_code error;
  if (fs::exists(folder, error) && !fs::is_directory(folder, error)) {
    throw UsageError("--out \"" + folder.string() + "\" is a file, not a folder");
  }
  fs::create_directories(folder, error);
  if (error) throw OutputError("cannot create folder \"" + folder.string() + "\": " + error.message());
}

// Frames a render holds at once for their PNG writes: two per writing thread keep every
// thread busy while the next frame is drawn, at 2.8 MB a 1280x720 frame.
constexpr std::size_t kFramesInFlightPerThread = 2;

struct Totals {
  double simulate = 0.0;
  double draw = 0.0;
  double write = 0.0;  // on the drawing thread: video, contact sheet, handing the frame on
  double png = 0.0;    // compressing and writing PNGs, on the pipeline's threads
  std::size_t peak_particles = 0;
  std::size_t last_particles = 0;
};

// The frames of `range`, and the last of them.
std::uint64_t frames_in(const FrameRange& range) { return (range.last - range.first) / range.every + 1; }
std::uint64_t last_in(const FrameRange& range) { return range.first + (frames_in(range) - 1) * range.every; }

// The frames a World restored from `file` has simulated: its host time (the steps' time and
// the time owed) over the frame's, a whole number for a checkpoint written at the end of a
// frame (plume render --checkpoint; plume simulate --checkpoint at a step that ends one).
std::uint64_t frames_done(const World& world, double fps, const std::string& file) {
  const double frames = (world.time() + world.interpolation() * world.dt()) * fps;
  const double whole = std::round(frames);
  if (!(std::abs(frames - whole) < 1e-6)) {
    char at[64];
    std::snprintf(at, sizeof at, "%.6g", frames);
    throw UsageError("--resume: checkpoint \"" + file + "\" is at frame " + at +
                     " of this render, not at the end of a frame (at " + std::to_string(world.steps_taken()) +
                     " steps)");
  }
  return static_cast<std::uint64_t>(whole);
}

// The step each frame [0, last] of the render ends on: the World's advance() pays 1/fps
// of time a frame in whole steps, the fraction carried (step_clock.hpp).
std::vector<std::uint64_t> frame_end_steps(std::uint64_t last, double frame_dt, double dt, int steps_per_frame) {
  std::vector<std::uint64_t> ends;
  double pending = 0.0, dropped = 0.0;
  std::uint64_t step = 0;
  for (std::uint64_t i = 0; i <= last; ++i) {
    step += pay_steps(pending, dropped, frame_dt, dt, static_cast<std::size_t>(steps_per_frame));
    ends.push_back(step);
  }
  return ends;
}

// A cache holds the frames the render needs when each ends on a cached step, and each
// effect's file of it is there; checked before any work.
// The frames a render from a cache reads without drawing them: those whose positions are
// still in the trails of a frame it draws, the longest trail's reach before it.
struct TrailLead {
  FrameRange range;
  std::uint64_t frames = 0;  // how far back the longest trail reaches, in frames

  [[nodiscard]] std::uint64_t first_read() const { return range.first > frames ? range.first - frames : 0; }
  [[nodiscard]] bool feeds_trails(std::uint64_t i) const {
    if (frames == 0 || i >= range.last) return false;
    const std::uint64_t next =
        i < range.first ? range.first : range.first + ((i - range.first) / range.every + 1) * range.every;
    return next <= range.last && next - i <= frames;
  }
  [[nodiscard]] bool reads(std::uint64_t i) const { return range.contains(i) || feeds_trails(i); }
};

void check_cache_covers(const CachedFrames& cache, const World& world, const TrailLead& lead,
                        const std::vector<std::uint64_t>& ends, const std::string& folder, double fps) {
  const FrameRange& range = lead.range;
  std::uint64_t spacing = 0;  // the steps apart every frame read is
  for (std::uint64_t i = lead.first_read(); i <= range.last; ++i) {
    if (lead.reads(i)) spacing = std::gcd(spacing, ends[i]);
  }
  for (std::uint64_t i = lead.first_read(); i <= range.last; ++i) {
    if (!lead.reads(i)) continue;
    if (ends[i] % cache.steps_apart() != 0) {
      char times[160];
      std::snprintf(times, sizeof times, "a frame every %llu steps (%.6g s), but frames at %.6g fps end on step %llu",
                    static_cast<unsigned long long>(cache.steps_apart()),
                    static_cast<double>(cache.steps_apart()) * world.dt(), fps, static_cast<unsigned long long>(ends[i]));
      throw CacheError("--from-cache: cache \"" + folder + "\" holds " + times + " (frame " + std::to_string(i) +
                       "): cache with --cache-every " + std::to_string(spacing) + " (or a divisor of it)");
    }
    for (std::size_t slot = 0; slot < world.slot_count(); ++slot) {
      const std::filesystem::path file =
          cache.file(std::string(world.slot_stats(slot).name), ends[i] / cache.steps_apart());
      std::error_code error;
      if (!fs::exists(file, error)) {
        throw CacheError("--from-cache: cache \"" + file.string() + "\" is missing: frame " + std::to_string(i) +
                         " of this render needs it (step " + std::to_string(ends[i]) + ")");
      }
    }
  }
}

void count_particles(const RenderScene& scene, Totals& totals) {
  totals.last_particles = 0;
  for (const ParticleView& layer : scene.layers) totals.last_particles += layer.count;
  totals.peak_particles = std::max(totals.peak_particles, totals.last_particles);
}

void print_summary(std::FILE* out, const RenderOptions& options, const FrameNames& names, const FrameRange& range,
                   double fps, const Totals& totals, double wall, int threads) {
  const std::uint64_t frames = frames_in(range);
  const auto per_frame = [frames](double seconds) { return 1e3 * seconds / static_cast<double>(frames); };
  std::fprintf(out, "scene      %s\n", options.scene ? options.scene->c_str() : "showcase (built in)");
  std::fprintf(out, "frames     %llu of %dx%d at %.6g fps: %.6g s of scene time\n",
               static_cast<unsigned long long>(frames), options.width, options.height, fps,
               static_cast<double>(frames) / fps);
  std::fprintf(out, "quality    %s\n", options.quality == RenderQuality::final
                                           ? "final (float target, bloom, filmic tone map)"
                                           : "draft (8-bit, no bloom)");
  if (options.motion_blur > 1) {
    std::fprintf(out, "blur       %d samples a frame, averaged\n", options.motion_blur);
  }
  std::fprintf(out, "particles  %zu in the last frame, %zu at most\n", totals.last_particles, totals.peak_particles);
  if (options.from_cache) {
    std::fprintf(out, "cache      %s: %.2f ms per frame read, nothing simulated\n", options.from_cache->c_str(),
                 per_frame(totals.simulate));
  } else {
    std::fprintf(out, "simulate   %.2f ms per frame\n", per_frame(totals.simulate));
  }
  std::fprintf(out, "render     %.2f ms per frame (draw and read back %.2f, video and hand-off %.2f)\n",
               per_frame(totals.draw + totals.write), per_frame(totals.draw), per_frame(totals.write));
  std::fprintf(out, "png        %.2f ms per frame, compressed and written beside the drawing\n",
               per_frame(totals.png));
  std::fprintf(out, "wall       %.2f s on %d threads\n", wall, threads);
  std::fprintf(out, "output     %s", names(range.first).string().c_str());
  if (frames > 1) std::fprintf(out, " ... %s", names(last_in(range)).string().c_str());
  std::fprintf(out, "\n");
  if (options.video) std::fprintf(out, "video      %s\n", options.video->c_str());
  if (options.contact_sheet) std::fprintf(out, "contact    %s\n", options.contact_sheet->c_str());
}

}  // namespace

void render(const RenderOptions& options, std::FILE* out) {
  Scene scene = options.scene ? load_scene(*options.scene) : showcase_scene();
  if (options.seed) scene.set_seed(*options.seed);
  const std::uint64_t seed = scene.seed();
  const double fps = options.fps.value_or(scene.fps());
  const std::uint64_t frames = frame_count(options, scene, fps);
  const int threads = options.threads.value_or(scene.threads());
  // The frames drawn: all, or those of --frame-range, numbered as in the whole clip.
  const FrameRange range = options.frame_range.value_or(FrameRange{0, frames - 1, 1});
  if (range.last >= frames) {
    throw UsageError("--frame-range: frame " + std::to_string(range.last) + " is past the clip's last, frame " +
                     std::to_string(frames - 1) + " (--frames or --duration makes the clip longer)");
  }

  // Every output is checked before any work, so a refusal costs nothing and writes nothing.
  const FrameNames names(options.out, frames);
  for (std::uint64_t i = range.first; i <= range.last; i += range.every) refuse_existing(names(i), options.force);
  if (options.checkpoint) {
    AtomicOutputFile::remove_abandoned_temporaries(*options.checkpoint);
    AtomicOutputFile probe(*options.checkpoint);
  }
  if (options.video) refuse_existing(*options.video, options.force);
  if (options.contact_sheet) refuse_existing(*options.contact_sheet, options.force);
  if (options.video) AtomicOutputFile::remove_abandoned_temporaries(*options.video);
  if (options.contact_sheet) AtomicOutputFile::remove_abandoned_temporaries(*options.contact_sheet);
  std::optional<AtomicOutputFile> video_file, sheet_file;
  if (options.video) video_file.emplace(*options.video);
  if (options.contact_sheet) sheet_file.emplace(*options.contact_sheet);
  prepare_folder(options.out);
  // The frames appear under their names together, once the whole clip (and its video) is
  // done: a run that fails part way leaves no partial clip.
  const StagingFolder staging(options.out);

  // llvmpipe rasterises on threads of its own, as many as cores unless told: a count
  // asked for holds there too, unless the environment already says.
  if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
  const tbb::global_control thread_limit(
      tbb::global_control::max_allowed_parallelism,
      static_cast<std::size_t>(std::max(threads, tbb::info::default_concurrency())));
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);

  Renderer renderer(options.width, options.height, RenderStyle{.spring_lines = options.spring_lines, .quality = options.quality});
  std::optional<VideoEncoder> video;
  if (video_file) video.emplace(video_file->temporary_path(), options.width, options.height, fps);
  std::optional<ContactSheet> sheet;
  if (sheet_file) sheet.emplace(frames, options.width, options.height);

  // A frame is 1/fps of scene time, however many steps that is.
  const double frame_dt = 1.0 / fps;
  const auto steps_per_frame = static_cast<int>(std::min(1e6, std::ceil(frame_dt / scene.dt()))) + 1;
  World world(std::move(scene), {.threads = threads, .max_steps_per_advance = steps_per_frame});
  std::uint64_t state_fingerprint = 0;
  if (options.resume || options.checkpoint || options.from_cache) {
    const std::string text =
        options.scene ? read_text_file(*options.scene, "scene") : std::string(showcase_scene_text());
    state_fingerprint = run_fingerprint(text, world, seed);
  }
  // Frames before the range are simulated, not drawn; a checkpoint skips those it holds.
  std::uint64_t first_frame = 0;
  if (options.resume) {
    restore_checkpoint(world, *options.resume, state_fingerprint);
    first_frame = frames_done(world, fps, *options.resume);
    if (first_frame > range.first) {
      throw UsageError("--resume: checkpoint \"" + *options.resume + "\" ends frame " + std::to_string(first_frame - 1) +
                       ", past the first frame to render, " + std::to_string(range.first));
    }
  }

  // From a cache, nothing is simulated: each frame's particles are read at the step it ends on.
  std::optional<CachedFrames> cache;
  std::vector<std::uint64_t> frame_ends;
  TrailLead cache_lead{.range = range};
  if (options.from_cache) {
    cache.emplace(world, *options.from_cache, state_fingerprint);
    frame_ends = frame_end_steps(range.last, frame_dt, world.dt(), steps_per_frame);
    cache_lead.frames = cache->longest_trail();
    check_cache_covers(*cache, world, cache_lead, frame_ends, *options.from_cache, fps);
    first_frame = cache_lead.first_read();
  }

  // Declared after the staging folder, so its jobs end before the folder is cleaned up.
  const int pipeline_threads = threads == 0 ? tbb::info::default_concurrency() : threads;
  FramePipeline pipeline(threads, kFramesInFlightPerThread * static_cast<std::size_t>(pipeline_threads));

  RenderProgress progress(out, frames_in(range), isatty(fileno(out)) != 0);
  Totals totals;
  const auto start = Clock::now();
  std::size_t faults_seen = 0;
  std::uint64_t drawn = 0;
  // With motion blur a frame is simulated in N parts, drawn after each; frames outside the
  // range are simulated the same way, so the frames drawn see the same simulation.
  const int samples = options.motion_blur;
  for (std::uint64_t i = first_frame; i <= range.last; ++i) {
    // Asked to stop with a checkpoint to write: the frames drawn so far appear, the
    // checkpoint holds the state at their end, and the range goes on from frame i (status 4).
    if (options.checkpoint && stop_signal() != 0) {
      pipeline.finish();
      for (std::uint64_t j = range.first; j < i; j += range.every) staging.publish(names.file_name(j));
      write_checkpoint(*options.checkpoint, world, state_fingerprint);
      const std::uint64_t next =
          i <= range.first ? range.first : range.first + (i - range.first + range.every - 1) / range.every * range.every;
      const std::string rest = std::to_string(next) + "-" + std::to_string(range.last);
      throw StopCheckpointed("stopped by " + signal_name(stop_signal()) + " at frame " + std::to_string(i) +
                             "; checkpoint \"" + *options.checkpoint + "\" holds it (resume with --resume " +
                             *options.checkpoint + " --frame-range " + rest +
                             (range.every > 1 ? "x" + std::to_string(range.every) : "") + ")");
    }
    stop_if_requested();
    const bool drawn_frame = range.contains(i);
    const Image* image = nullptr;
    if (cache) {
      // From a cache: a frame is read when it is drawn, or when its positions are still in
      // the trails of a frame drawn after it.
      if (!drawn_frame && !cache_lead.feeds_trails(i)) continue;
      auto t = Clock::now();
      RenderScene frame_scene = render_scene_of(world);
      frame_scene.layers = cache->at_step(frame_ends[i]);
      frame_scene.colliders = cache->colliders_at_step(frame_ends[i]);
      totals.simulate += seconds_since(t);
      if (!drawn_frame) {
        arena.execute([&] { renderer.observe(frame_scene); });
        continue;
      }
      count_particles(frame_scene, totals);
      t = Clock::now();
      arena.execute([&] { image = &renderer.render(frame_scene); });
      totals.draw += seconds_since(t);
    } else {
      for (int sample = 0; sample < samples; ++sample) {
        auto t = Clock::now();
        world.advance(frame_dt / samples);
        stop_on_fault(world, faults_seen);
        totals.simulate += seconds_since(t);
        if (!drawn_frame) continue;
        const RenderScene frame_scene = render_scene_of(world);
        if (sample + 1 == samples) count_particles(frame_scene, totals);
        t = Clock::now();
        arena.execute([&] { image = renderer.render_sample(frame_scene, sample, samples); });
        totals.draw += seconds_since(t);
      }
      // A frame not drawn still gives its trails their newest points.
      if (!drawn_frame) {
        arena.execute([&] { renderer.observe(render_scene_of(world)); });
        continue;
      }
    }

    auto t = Clock::now();

    if (video) video->write(*image);
    if (sheet) sheet->add(i, *image);
    pipeline.submit(*image, [staged = staging.staged(names.file_name(i)), name = names(i)](const Image& frame) {
      AtomicOutputFile frame_file(staged);
      write_png(frame_file.stream(), frame, name);
      frame_file.commit();
    });
    totals.write += seconds_since(t);
    progress.update(++drawn, seconds_since(start));
  }
  pipeline.finish();
  totals.png = pipeline.job_seconds();
  progress.finish();

  if (video) video->finish();
  if (sheet) write_png(sheet_file->stream(), sheet->image(), *options.contact_sheet);
  // The last chance to stop: from here on the outputs appear.
  stop_if_requested();
  if (options.checkpoint) write_checkpoint(*options.checkpoint, world, state_fingerprint);
  for (std::uint64_t i = range.first; i <= range.last; i += range.every) staging.publish(names.file_name(i));
  if (video_file) video_file->commit();
  if (sheet_file) sheet_file->commit();
  print_summary(out, options, names, range, fps, totals, seconds_since(start), arena.max_concurrency());
}

}  // namespace plume::cli
