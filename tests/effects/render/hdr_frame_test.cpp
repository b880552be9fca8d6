// Final-quality frames: the filmic tone map is monotonic and maps 0 to 0, the pixels
// follow its formula, and bloom spreads light only around pixels brighter than its
// threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/render/tone_map.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"

namespace plume {
namespace {

using testing_support::front_camera;

RenderStyle final_black(float bloom_strength) {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::final;
  style.bloom.strength = bloom_strength;
  return style;
}

int level(float display) { return static_cast<int>(std::lround(255.0f * display)); }

TEST(ToneMap, MapsZeroToZeroAndRisesUntilItSaturates) {
  EXPECT_EQ(filmic_tone_map(0.0f), 0.0f);
  float previous = 0.0f;
  for (int i = 1; i <= 7000; ++i) {  // up to 7, below saturation: strictly rising
    const float value = filmic_tone_map(1e-3f * static_cast<float>(i));
    ASSERT_GT(value, previous) << "at " << 1e-3f * static_cast<float>(i);
    previous = value;
  }
  for (int i = 7000; i <= 100000; i += 10) {  // then never falling, and at most 1
    const float value = filmic_tone_map(1e-3f * static_cast<float>(i));
    ASSERT_GE(value, previous);
    ASSERT_LE(value, 1.0f);
    previous = value;
  }
  EXPECT_EQ(filmic_tone_map(100.0f), 1.0f);
}

TEST(ToneMap, FinalPixelsFollowTheCurveOfExposureTimesLight) {
  // An empty frame is its background everywhere, tone mapped.
  const std::vector<float> backgrounds = {0.0f, 0.03f, 0.1f, 0.25f, 0.5f, 0.9f};
  const float exposure = 1.7f;
  for (const float background : backgrounds) {
    RenderStyle style = final_black(0.0f);
    style.background = {background, 0.5f * background, 0.0f};
    style.exposure = exposure;
    Renderer renderer(16, 8, style);
    const Image& image = renderer.render(RenderScene{front_camera(), {}, {}});
    const std::uint8_t* p = image.pixel(5, 3);
    EXPECT_NEAR(p[0], level(filmic_tone_map(exposure * background)), 1) << background;
    EXPECT_NEAR(p[1], level(filmic_tone_map(exposure * 0.5f * background)), 1) << background;
    EXPECT_EQ(p[2], 0) << background;
  }
}

// One bright additive sprite on the left (light 8 at its core, past the threshold of 1)
// and one dim one on the right (0.6, below it), 64 pixels apart.
struct TwoSprites {
  ParticlePool pool{PoolDescription{2, ColumnGroup::colour | ColumnGroup::size}};
  TwoSprites() {
    pool.spawn(2);
    const float x[2] = {-4.0f, 4.0f};
    const float light[2] = {8.0f, 0.6f};
    for (std::size_t i = 0; i < 2; ++i) {
      pool.column(Attribute::px)[i] = x[i];
      pool.column(Attribute::py)[i] = 0.0f;
      pool.column(Attribute::pz)[i] = 0.0f;
      pool.column(Attribute::red)[i] = light[i];
      pool.column(Attribute::green)[i] = light[i];
      pool.column(Attribute::blue)[i] = light[i];
      pool.column(Attribute::alpha)[i] = 1.0f;
      pool.column(Attribute::size)[i] = 1.0f;
    }
  }
};

Image draw(const ParticlePool& pool, const RenderStyle& style, int width, int height) {
  Renderer renderer(width, height, style);
  const std::vector<ParticleView> layers = {pool_view(pool, BlendMode::additive)};
  return renderer.render(RenderScene{front_camera(), layers, {}});
}

TEST(Bloom, SpreadsLightOnlyAroundBrightPixels) {
  constexpr int kWidth = 128, kHeight = 64;
  const TwoSprites sprites;
  const Image plain = draw(sprites.pool, final_black(0.0f), kWidth, kHeight);
  const Image bloomed = draw(sprites.pool, final_black(1.0f), kWidth, kHeight);

  // The sprites' centres: the light-weighted centroids of each half of the plain frame.
  const auto centroid = [&](int from, int to) {
    double sum = 0.0, sx = 0.0, sy = 0.0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = from; x < to; ++x) {
        const double b = plain.pixel(x, y)[0];
        sum += b;
        sx += b * (x + 0.5);
        sy += b * (y + 0.5);
      }
    }
    return std::array<double, 3>{sx / sum, sy / sum, sum};
  };
  const auto bright = centroid(0, kWidth / 2), dim = centroid(kWidth / 2, kWidth);
  ASSERT_GT(bright[2], 0.0);
  ASSERT_GT(dim[2], 0.0);
  const auto distance = [](const std::array<double, 3>& c, int x, int y) {
    return std::hypot(x + 0.5 - c[0], y + 0.5 - c[1]);
  };

  int ring = 0, ring_brighter = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int before = plain.pixel(x, y)[0], after = bloomed.pixel(x, y)[0];
      // Bloom only adds light.
      ASSERT_GE(after + 1, before) << x << "," << y;
      // Around the dim sprite (which never passes the threshold) nothing changes.
      if (distance(dim, x, y) < 24.0) {
        ASSERT_LE(std::abs(after - before), 1) << x << "," << y;
      }
      // Just outside the bright sprite's disc (radius ~4 pixels), light appears.
      const double r = distance(bright, x, y);
      if (r > 6.0 && r < 10.0) {
        ++ring;
        EXPECT_EQ(before, 0) << x << "," << y;
        ring_brighter += after >= before + 3 ? 1 : 0;
      }
    }
  }
  ASSERT_GT(ring, 50);
  EXPECT_EQ(ring_brighter, ring);
}

TEST(Bloom, LeavesAFrameWithNothingAboveTheThresholdAsItIs) {
  TwoSprites sprites;
  sprites.pool.column(Attribute::red)[0] = 0.9f;  // the bright sprite dimmed below 1
  sprites.pool.column(Attribute::green)[0] = 0.9f;
  sprites.pool.column(Attribute::blue)[0] = 0.9f;
  const Image plain = draw(sprites.pool, final_black(0.0f), 96, 48);
  const Image bloomed = draw(sprites.pool, final_black(1.0f), 96, 48);
  EXPECT_EQ(plain.rgb, bloomed.rgb);
}

}  // namespace
}  // namespace plume
