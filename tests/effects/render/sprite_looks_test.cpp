// Lit smoke and textured sprites as drawn: a lit sprite behind a dense puff (towards the
// light) comes out darker than one in front, and the other way round when the light comes
// from the other side; draft quality does not shade; the frame is the same bytes at 1, 2
// and 7 threads; a textured sprite's pixels are its texture's texels, sampled upright (a
// flame is not symmetric top to bottom, so a flipped one would not match).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/render/sprite_textures.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"
#include "tests/effects/render/scatter.hpp"

namespace plume {
namespace {

constexpr int kSide = 64;

using testing_support::front_camera;

using testing_support::scatter;

// A grey puff of `n` opaque sprites within 0.4 m of the origin and, last, two probes 2 m
// above and below it, all one lit alpha layer.
ParticlePool smoke(std::size_t n) {
  ParticlePool pool(PoolDescription{n + 2, ColumnGroup::colour | ColumnGroup::size});
  pool.spawn(n + 2);
  for (std::size_t i = 0; i < n + 2; ++i) {
    const auto k = static_cast<std::uint32_t>(3 * i);
    const bool probe = i >= n;
    pool.column(Attribute::px)[i] = probe ? 0.0f : 0.4f * scatter(k);
    pool.column(Attribute::py)[i] = probe ? (i == n ? 2.0f : -2.0f) : 0.4f * scatter(k + 1);
    pool.column(Attribute::pz)[i] = probe ? 0.0f : 0.4f * scatter(k + 2);
    for (const Attribute a : {Attribute::red, Attribute::green, Attribute::blue}) pool.column(a)[i] = 0.5f;
    pool.column(Attribute::alpha)[i] = 1.0f;
    pool.column(Attribute::size)[i] = probe ? 0.8f : 0.3f;
  }
  return pool;
}

Image draw(const ParticlePool& pool, const Light& light, RenderQuality quality, int threads = 1) {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = quality;
  Renderer renderer(kSide, kSide, style);
  ParticleView view = pool_view(pool, BlendMode::alpha);
  view.lit = true;
  const std::vector<ParticleView> layers = {view};
  Image image(kSide, kSide);
  tbb::task_arena(threads).execute([&] { image = renderer.render(RenderScene{front_camera(), layers, {}, light}); });
  return image;
}

// The probes' centres: 2 m above and below the origin, 10 m from the eye.
int probe_row(float y) {
  const double pixels_per_metre = kSide / (2.0 * std::tan(22.5 * std::numbers::pi / 180.0));
  return static_cast<int>(kSide / 2 - y * pixels_per_metre / 10.0);
}

TEST(LitSmoke, ASpriteBehindADensePuffTowardsTheLightIsDarkerThanOneInFront) {
  const ParticlePool pool = smoke(300);
  Light from_above;
  from_above.direction = {0.0f, 1.0f, 0.0f};
  const Image lit = draw(pool, from_above, RenderQuality::final);
  const int above = lit.pixel(kSide / 2, probe_row(2.0f))[0], below = lit.pixel(kSide / 2, probe_row(-2.0f))[0];
  EXPECT_GT(above, below + 40) << above << " above, " << below << " below";
  Light from_below = from_above;
  from_below.direction = {0.0f, -1.0f, 0.0f};
  const Image flipped = draw(pool, from_below, RenderQuality::final);
  EXPECT_EQ(flipped.pixel(kSide / 2, probe_row(-2.0f))[0], above);
  EXPECT_EQ(flipped.pixel(kSide / 2, probe_row(2.0f))[0], below);
  // Draft does not shade: the two probes alike.
  const Image draft = draw(pool, from_above, RenderQuality::draft);
  EXPECT_EQ(draft.pixel(kSide / 2, probe_row(2.0f))[0], draft.pixel(kSide / 2, probe_row(-2.0f))[0]);
}

TEST(LitSmoke, TheFrameIsTheSameAtAnyThreadCount) {
  const ParticlePool pool = smoke(12000);  // three of the shadow grid's chunks
  const Light light;
  const Image one = draw(pool, light, RenderQuality::final, 1);
  EXPECT_EQ(one.rgb, draw(pool, light, RenderQuality::final, 2).rgb);
  EXPECT_EQ(one.rgb, draw(pool, light, RenderQuality::final, 7).rgb);
}

// The texture array's layer l sampled bilinearly at (s, t) in [0, 1]^2, t down, as GL does
// with clamped edges.
double texel(const SpriteTextures& t, int l, double s, double u) {
  const auto at = [&](int column, int row) {
    column = std::clamp(column, 0, t.side - 1);
    row = std::clamp(row, 0, t.side - 1);
    return static_cast<double>(t.layer(l)[static_cast<std::size_t>(row * t.side + column)]);
  };
  const double x = s * t.side - 0.5, y = u * t.side - 0.5;
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

TEST(SpriteTexturesDrawn, ATexturedSpritesPixelsAreItsTexels) {
  // One white additive flame sprite 48 pixels across at the image's centre, at draft
  // quality so that a pixel is 255 x the texel.
  constexpr int kPixels = 48;
  const double pixels_per_metre = kSide / (2.0 * std::tan(22.5 * std::numbers::pi / 180.0));
  ParticlePool pool(PoolDescription{1, ColumnGroup::life | ColumnGroup::colour | ColumnGroup::size});
  pool.spawn(1);
  for (const Attribute a : {Attribute::px, Attribute::py, Attribute::pz}) pool.column(a)[0] = 0.0f;
  for (const Attribute a : {Attribute::red, Attribute::green, Attribute::blue, Attribute::alpha}) pool.column(a)[0] = 1.0f;
  pool.column(Attribute::size)[0] = static_cast<float>(kPixels * 10.0 / pixels_per_metre);
  pool.column(Attribute::age)[0] = 0.3f;
  ParticleView view = pool_view(pool, BlendMode::additive);
  view.sprite = SpriteShape::flame;
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;
  Renderer renderer(kSide, kSide, style);
  const std::vector<ParticleView> layers = {view};
  const Image image = renderer.render(RenderScene{front_camera(), layers, {}});
  const SpriteTextures textures = make_sprite_textures();
  const int layer = static_cast<int>(sprite_layer(SpriteShape::flame, pool.serial()[0], 0.3f)) - 1;
  const int first = kSide / 2 - kPixels / 2;
  for (int y = 0; y < kPixels; ++y) {
    for (int x = 0; x < kPixels; ++x) {
      const double expected = texel(textures, layer, (x + 0.5) / kPixels, (y + 0.5) / kPixels);
      const int got = image.pixel(first + x, first + y)[0];
      ASSERT_NEAR(got, expected, 3.0) << "at " << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace plume
