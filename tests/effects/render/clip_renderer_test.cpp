// The public ClipRenderer: a World's frame from its camera or the host's, the same bytes at
// any thread count, and PNG files that appear whole or not at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <plume/clip_renderer.hpp>

#include "effects/render/png_file.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

// A campfire 10 m in front of the scene's camera.
World campfire(int threads) {
  World world(parse_scene(R"({"camera": {"eye": [0, 1, 10], "target": [0, 1, 0]},
      "effects": [{"type": "fire", "name": "campfire"}]})", "clip.json"), {.threads = threads});
  for (int i = 0; i < 120; ++i) world.step();
  return world;
}

std::size_t lit_pixels(std::span<const std::uint8_t> rgb) {
  std::size_t lit = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) lit += rgb[i] > 128 && rgb[i + 1] > 64;  // flame colours
  return lit;
}

TEST(ClipRenderer, DrawsTheWorldFromItsCameraAndNothingWhenLookingAway) {
  const World world = campfire(2);
  ClipRenderer renderer(160, 90);
  EXPECT_EQ(renderer.width(), 160);
  EXPECT_EQ(renderer.height(), 90);
  const std::span<const std::uint8_t> frame = renderer.draw(world);
  const std::vector<std::uint8_t> seen(frame.begin(), frame.end());
  ASSERT_EQ(seen.size(), 160u * 90u * 3u);
  EXPECT_GT(lit_pixels(seen), 20u);  // the flames show
  Camera away = world.camera();
  away.target = {0.0f, 1.0f, 20.0f};  // behind the eye
  EXPECT_EQ(lit_pixels(renderer.draw(world, away)), 0u);
}

TEST(ClipRenderer, FramesAreTheSameAtAnyThreadCount) {
  ClipRenderer renderer(96, 64);
  const std::span<const std::uint8_t> first = renderer.draw(campfire(1));
  const std::vector<std::uint8_t> one(first.begin(), first.end());
  const std::span<const std::uint8_t> four = renderer.draw(campfire(4));
  EXPECT_TRUE(std::equal(one.begin(), one.end(), four.begin(), four.end()));
}

TEST(ClipRenderer, WritesThePngWholeOrNotAtAll) {
  const fs::path folder = fs::temp_directory_path() / ("plume_clip_renderer_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  ClipRenderer renderer(64, 48);
  EXPECT_THROW(renderer.write_png((folder / "early.png").string()), RenderError);  // nothing drawn yet
  const World world = campfire(2);
  const std::span<const std::uint8_t> drawn = renderer.draw(world);
  const std::vector<std::uint8_t> frame(drawn.begin(), drawn.end());
  const fs::path png = folder / "frame.png";
  renderer.write_png(png.string());
  EXPECT_EQ(read_png(png).rgb, frame);
  // A folder that does not exist: the reason, and nothing left behind.
  try {
    renderer.write_png((folder / "missing" / "frame.png").string());
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
  std::vector<std::string> left;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) left.push_back(entry.path().filename());
  EXPECT_EQ(left, std::vector<std::string>{"frame.png"});
  fs::remove_all(folder);
}

}  // namespace
}  // namespace plume
