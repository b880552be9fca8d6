// The procedural sprite textures: made the same every time, nothing at or beyond the
// sprite's rim, a puff thinning towards its rim on average, its variants and the flame's
// frames all different, and the flame's loop as smooth at its seam as between frames.
#include "effects/render/sprite_textures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <set>

namespace plume {
namespace {

// The texel's offset from the sprite's centre over its radius.
float radius_of(int row, int column, int side) {
  const float u = 2.0f * (column + 0.5f) / side - 1.0f;
  const float v = 1.0f - 2.0f * (row + 0.5f) / side;
  return std::sqrt(u * u + v * v);
}

// Mean absolute difference of two layers, in levels.
double difference(const SpriteTextures& t, int a, int b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < t.layer(a).size(); ++i) sum += std::abs(int{t.layer(a)[i]} - int{t.layer(b)[i]});
  return sum / static_cast<double>(t.layer(a).size());
}

TEST(SpriteTextures, AreMadeTheSameEveryTime) {
  const SpriteTextures first = make_sprite_textures();
  EXPECT_EQ(first.layers, kPuffVariants + kFlameFrames);
  EXPECT_EQ(first.texels.size(), static_cast<std::size_t>(first.layers * first.side * first.side));
  EXPECT_EQ(first.texels, make_sprite_textures().texels);
}

TEST(SpriteTextures, EveryLayerIsEmptyAtAndBeyondTheRimAndLitInside) {
  const SpriteTextures t = make_sprite_textures();
  for (int l = 0; l < t.layers; ++l) {
    int lit = 0;
    for (int row = 0; row < t.side; ++row) {
      for (int column = 0; column < t.side; ++column) {
        const std::uint8_t a = t.layer(l)[static_cast<std::size_t>(row * t.side + column)];
        if (radius_of(row, column, t.side) >= 1.0f) {
          ASSERT_EQ(a, 0) << "layer " << l << " at " << row << "," << column;
        }
        lit += a > 0 ? 1 : 0;
      }
    }
    EXPECT_GT(lit, t.side * t.side / 10) << "layer " << l;
  }
}

TEST(SpriteTextures, APuffThinsTowardsItsRimOnAverage) {
  const SpriteTextures t = make_sprite_textures();
  for (int l = 0; l < kPuffVariants; ++l) {
    std::array<double, 4> sum{}, count{};
    for (int row = 0; row < t.side; ++row) {
      for (int column = 0; column < t.side; ++column) {
        const float r = radius_of(row, column, t.side);
        if (r >= 1.0f) continue;
        const auto ring = static_cast<std::size_t>(4.0f * r);
        sum[ring] += t.layer(l)[static_cast<std::size_t>(row * t.side + column)];
        count[ring] += 1.0;
      }
    }
    for (std::size_t ring = 1; ring < 4; ++ring) {
      EXPECT_LT(sum[ring] / count[ring], sum[ring - 1] / count[ring - 1]) << "variant " << l << ", ring " << ring;
    }
  }
}

TEST(SpriteTextures, PuffVariantsAndFlameFramesDifferAndTheFlameLoopsWithoutASeam) {
  const SpriteTextures t = make_sprite_textures();
  for (int a = 0; a < kPuffVariants; ++a) {
    for (int b = a + 1; b < kPuffVariants; ++b) EXPECT_GT(difference(t, a, b), 2.0) << a << " vs " << b;
  }
  double largest_step = 0.0;
  for (int f = 0; f < kFlameFrames; ++f) {
    const int next = kPuffVariants + (f + 1) % kFlameFrames;
    const double step = difference(t, kPuffVariants + f, next);
    EXPECT_GT(step, 1.0) << "flame frame " << f << " to the next";
    if (f + 1 < kFlameFrames) largest_step = std::max(largest_step, step);
  }
  // From the last frame back to the first no more than any other step, allowing for noise.
  EXPECT_LT(difference(t, kPuffVariants + kFlameFrames - 1, kPuffVariants), 1.5 * largest_step);
}

TEST(SpriteTextures, AParticleKeepsItsPuffAndItsFlameFlickersWithAge) {
  EXPECT_EQ(sprite_layer(SpriteShape::round, 5, 1.0f), 0.0f);
  std::set<float> puffs, frames;
  for (std::uint64_t id = 0; id < 16; ++id) {
    EXPECT_EQ(sprite_layer(SpriteShape::puff, id, 0.0f), sprite_layer(SpriteShape::puff, id, 3.0f));
    puffs.insert(sprite_layer(SpriteShape::puff, id, 0.0f));
  }
  EXPECT_EQ(puffs.size(), static_cast<std::size_t>(kPuffVariants));
  EXPECT_EQ(*puffs.begin(), 1.0f);
  for (int step = 0; step < 24; ++step) frames.insert(sprite_layer(SpriteShape::flame, 7, static_cast<float>(step) / 24.0f));
  EXPECT_EQ(frames.size(), static_cast<std::size_t>(kFlameFrames));  // a second of age plays every frame
  EXPECT_EQ(*frames.begin(), static_cast<float>(1 + kPuffVariants));
}

}  // namespace
}  // namespace plume
