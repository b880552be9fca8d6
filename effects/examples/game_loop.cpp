// plume_game_loop: Plume embedded in a 60 Hz game loop (effects/examples/game_loop_demo.hpp),
// timing the simulation's share of every frame.
//   plume_game_loop [--frames N] [--threads T]
// Prints the frame-time percentiles, the live particles and the events the host read.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "effects/examples/game_loop_demo.hpp"

namespace {

struct Options {
  std::size_t frames = 1200;
  int threads = 0;
};

long parse_count(const char* text, const char* option, long least, long most) {
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < least || value > most) {
    throw std::invalid_argument(std::string(option) + " takes a whole number in [" + std::to_string(least) + ", " +
                                std::to_string(most) + "], got \"" + text + "\"");
  }
  return value;
}

Options parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc || (option != "--frames" && option != "--threads")) {
      throw std::invalid_argument("usage: plume_game_loop [--frames N] [--threads T]; got \"" + option + "\"");
    }
    if (option == "--frames") options.frames = static_cast<std::size_t>(parse_count(argv[++i], "--frames", 1, 10'000'000));
    if (option == "--threads") options.threads = static_cast<int>(parse_count(argv[++i], "--threads", 0, plume::kMaxThreads));
  }
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options options = parse_options(argc, argv);
    plume::GameLoopDemo demo(options.threads);
    demo.warm_up();
    std::vector<double> milliseconds;
    milliseconds.reserve(options.frames);
    std::size_t events = 0;
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < options.frames; ++i) {
      const auto started = std::chrono::steady_clock::now();
      demo.frame();
      milliseconds.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
      // What a game does next: read the events (sounds, camera shake) and draw the views.
      events += demo.world().events().size();
      for (const plume::ParticleView& view : demo.world().particles()) drawn += view.count;
    }
    std::printf("frames        %zu at 60 Hz after %zu warm-up frames, %d threads\n", options.frames,
                demo.frames() - options.frames, demo.world().threads());
    std::printf("live          %zu particles in %zu views\n", demo.world().alive(), demo.world().particles().size());
    std::printf("events        %zu read, %.1f particles drawn a frame\n", events,
                static_cast<double>(drawn) / static_cast<double>(options.frames));
    std::printf("frame ms      p50 %.3f  p99 %.3f  max %.3f\n", plume::percentile(milliseconds, 0.50),
                plume::percentile(milliseconds, 0.99), plume::percentile(milliseconds, 1.0));
    std::printf("dropped time  %.3f s\n", demo.world().dropped_time());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plume_game_loop: %s\n", e.what());
    return 1;
  }
}
