#include "effects/render/frame_pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace plume {
namespace {

// Frame f is filled with the byte f * 37 + pixel index, so a job that saw another frame's
// pixels, or pixels the caller overwrote after submit(), sums to something else.
void fill(Image& image, std::uint64_t frame) {
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>(frame * 37 + i);
}

std::uint64_t checksum(const Image& image) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < image.rgb.size(); ++i) sum = sum * 1099511628211ull + image.rgb[i];
  return sum;
}

std::vector<std::uint64_t> sums_seen(int threads, std::size_t in_flight, std::size_t frames) {
  std::vector<std::uint64_t> seen(frames, 0);
  Image image(16, 8);
  FramePipeline pipeline(threads, in_flight);
  for (std::size_t f = 0; f < frames; ++f) {
    fill(image, f);
    pipeline.submit(image, [&seen, f](const Image& frame) { seen[f] = checksum(frame); });
  }
  pipeline.finish();
  return seen;
}

TEST(FramePipeline, EveryJobSeesItsOwnFrameAtAnyThreadCountAndDepth) {
  constexpr std::size_t kFrames = 24;
  std::vector<std::uint64_t> expected(kFrames);
  Image image(16, 8);
  for (std::size_t f = 0; f < kFrames; ++f) {
    fill(image, f);
    expected[f] = checksum(image);
  }
  for (const int threads : {1, 2, 7}) {
    for (const std::size_t in_flight : {1u, 3u}) {
      EXPECT_EQ(sums_seen(threads, in_flight, kFrames), expected) << threads << " threads, " << in_flight << " slots";
    }
  }
}

TEST(FramePipeline, HoldsAtMostItsSlotsOfFramesAtOnce) {
  std::atomic<int> running{0}, most{0};
  Image image(4, 4);
  FramePipeline pipeline(4, 2);  // more threads than slots: the slots are the bound
  for (int f = 0; f < 12; ++f) {
    pipeline.submit(image, [&](const Image&) {
      const int now = ++running;
      int seen = most.load();
      while (now > seen && !most.compare_exchange_weak(seen, now)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      --running;
    });
  }
  pipeline.finish();
  EXPECT_GE(most.load(), 1);
  EXPECT_LE(most.load(), 2);
}

TEST(FramePipeline, AFailedJobStopsTheClipWithItsError) {
  Image image(4, 4);
  std::vector<int> done;
  const auto clip = [&] {
    FramePipeline pipeline(2, 2);
    for (int f = 0; f < 8; ++f) {
      pipeline.submit(image, [f](const Image&) {
        if (f == 3) throw std::runtime_error("cannot write frame 3");
      });
      done.push_back(f);
    }
    pipeline.finish();
  };
  try {
    clip();
    FAIL() << "the failure was lost";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()), "cannot write frame 3");
  }
  // Frame 3's slot comes round again at frame 5: no frame after that is handed on.
  EXPECT_LE(done.size(), 5u);
}

}  // namespace
}  // namespace plume
