#include "effects/render/png_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "effects/render/render_error.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("plume-png-" + std::to_string(getpid()) + "-" + name);
}

TEST(PngFile, WritesAndReadsBackEveryPixel) {
  Image image(37, 11);  // odd sizes: no row padding assumed
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>((i * 7919u) % 251u);
  const fs::path path = scratch("round-trip.png");
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  write_png(file, image, path);
  ASSERT_EQ(std::fclose(file), 0);
  const Image back = read_png(path);
  fs::remove(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(PngFile, ReadingANonPngNamesTheFile) {
  const fs::path path = scratch("not-a.png");
  std::ofstream(path) << "plain text";
  try {
    (void)read_png(path);
    ADD_FAILURE() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  fs::remove(path);
}

// /dev/full takes no byte: ENOSPC, as on a full disk. The reason is the OS's, not libpng's
// "Write Error", whether the image fills stdio's buffer or only the final flush fails.
TEST(PngFile, AWriteToAFullDiskNamesTheFileAndTheReason) {
  for (const int side : {4, 256}) {
    Image image(side, side);
    for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<std::uint8_t>((i * 7919u) % 251u);
    std::FILE* full = std::fopen("/dev/full", "wb");
    ASSERT_NE(full, nullptr);
    try {
      write_png(full, image, "out/frame_0000.png");
      ADD_FAILURE() << "expected RenderError for a " << side << "-pixel square";
    } catch (const RenderError& e) {
      EXPECT_EQ(std::string(e.what()), "cannot write PNG \"out/frame_0000.png\": No space left on device") << side;
    }
    std::fclose(full);
  }
}

}  // namespace
}  // namespace plume
