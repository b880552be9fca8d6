#include "effects/render/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace plume {
namespace {

Image flat(int width, int height, std::uint8_t value) {
  Image image(width, height);
  std::fill(image.rgb.begin(), image.rgb.end(), value);
  return image;
}

TEST(ContactSheet, PicksTwelveEvenlySpacedFramesFirstAndLastIncluded) {
  const ContactSheet sheet(111, 640, 360);
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < 111; ++i) {
    if (sheet.wants(i)) picked.push_back(i);
  }
  EXPECT_EQ(picked, (std::vector<std::size_t>{0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110}));
}

TEST(ContactSheet, AShortClipShowsEveryFrame) {
  const ContactSheet sheet(3, 64, 48);
  EXPECT_EQ(sheet.tiles(), 3u);
  EXPECT_TRUE(sheet.wants(0) && sheet.wants(1) && sheet.wants(2));
  // One row of three full-size tiles with gaps between and round them.
  EXPECT_EQ(sheet.image().width, 3 * 64 + 4 * ContactSheet::kGap);
  EXPECT_EQ(sheet.image().height, 48 + 2 * ContactSheet::kGap);
}

TEST(ContactSheet, ShrinksFramesIntoTheirTilesByAWholeFactor) {
  ContactSheet sheet(24, 1280, 720);  // shrunk 4x to 320x180, four columns, three rows
  ASSERT_EQ(sheet.image().width, 4 * 320 + 5 * ContactSheet::kGap);
  ASSERT_EQ(sheet.image().height, 3 * 180 + 4 * ContactSheet::kGap);
  Image frame = flat(1280, 720, 0);
  // A 2x2 block of 200 at the corner of each 4x4 cell averages to 50.
  for (int y = 0; y < 720; ++y) {
    for (int x = 0; x < 1280; ++x) {
      if (x % 4 < 2 && y % 4 < 2) frame.pixel(x, y)[1] = 200;
    }
  }
  sheet.add(23, frame);  // the last frame: the last tile, bottom right
  const int left = ContactSheet::kGap + 3 * (320 + ContactSheet::kGap);
  const int top = ContactSheet::kGap + 2 * (180 + ContactSheet::kGap);
  EXPECT_EQ(sheet.image().pixel(left + 100, top + 90)[1], 50);
  EXPECT_EQ(sheet.image().pixel(left + 100, top + 90)[0], 0);
  // Frames that are not tiles change nothing.
  const std::vector<std::uint8_t> before = sheet.image().rgb;
  sheet.add(1, flat(1280, 720, 255));
  EXPECT_EQ(sheet.image().rgb, before);
}

}  // namespace
}  // namespace plume
