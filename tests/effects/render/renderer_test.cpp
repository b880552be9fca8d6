// The renderer's pixels on scenes small enough to work out by hand: where a sprite lands,
// how its size follows distance, how additive and alpha blending combine, that alpha
// sprites are drawn back to front whatever their order in the pool, that springs and
// grounds show, and that frames do not depend on the thread count.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/forces/spring_set.hpp"
#include "core/plane_collider.hpp"
#include "effects/render/render_error.hpp"
#include "effects/render/renderer.hpp"
#include "effects/scene/float3_conversion.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"

namespace plume {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

using testing_support::front_camera;

struct Sprite {
  Vec3f position;
  std::array<float, 4> colour;  // r, g, b, a
  float size;
};

ParticlePool pool_of(const std::vector<Sprite>& sprites) {
  ParticlePool pool(PoolDescription{sprites.size(), ColumnGroup::colour | ColumnGroup::size});
  pool.spawn(sprites.size());
  for (std::size_t i = 0; i < sprites.size(); ++i) {
    pool.column(Attribute::px)[i] = sprites[i].position.x();
    pool.column(Attribute::py)[i] = sprites[i].position.y();
    pool.column(Attribute::pz)[i] = sprites[i].position.z();
    pool.column(Attribute::red)[i] = sprites[i].colour[0];
    pool.column(Attribute::green)[i] = sprites[i].colour[1];
    pool.column(Attribute::blue)[i] = sprites[i].colour[2];
    pool.column(Attribute::alpha)[i] = sprites[i].colour[3];
    pool.column(Attribute::size)[i] = sprites[i].size;
  }
  return pool;
}

// A black background shows the sprites' light as it is; at draft quality the pixels are
// that light itself, clipped at 1 (the final tone map has its own tests: hdr_frame_test).
RenderStyle black() {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;
  return style;
}

// A pool to draw, as the World would show it: its blend mode and, for a spring mesh, its springs.
struct SpriteLayer {
  const ParticlePool* pool = nullptr;
  BlendMode blend = BlendMode::alpha;
  const SpringSet* springs = nullptr;
};

Image draw(Renderer& renderer, const std::vector<SpriteLayer>& layers, std::span<const Plane> grounds = {}) {
  std::vector<ParticleView> views;
  std::vector<std::vector<std::uint32_t>> spring_ends(layers.size());
  for (std::size_t l = 0; l < layers.size(); ++l) {
    ParticleView view = pool_view(*layers[l].pool, layers[l].blend);
    if (layers[l].springs != nullptr) {
      for (const DampedSpring& spring : layers[l].springs->springs()) spring_ends[l].insert(spring_ends[l].end(), {spring.a, spring.b});
      view.springs = spring_ends[l];
    }
    views.push_back(view);
  }
  std::vector<PlaneView> ground_views;
  for (const Plane& plane : grounds) ground_views.push_back({to_float3(plane.point), to_float3(plane.normal)});
  return renderer.render(RenderScene{front_camera(), views, ground_views});
}

int brightness(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] + p[1] + p[2];
}

int lit_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) n += brightness(image, x, y) > 0 ? 1 : 0;
  }
  return n;
}

TEST(Renderer, ASpriteAtTheCameraTargetLandsAtTheImageCentre) {
  Renderer renderer(kWidth, kHeight, black());
  const ParticlePool pool = pool_of({{{0, 0, 0}, {1, 1, 1, 1}, 1.0f}});
  const Image image = draw(renderer, {{&pool, BlendMode::additive}});
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  // The light's centroid, pixel centres at x + 0.5, is the image's centre.
  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double b = brightness(image, x, y);
      sum += b;
      sx += b * (x + 0.5);
      sy += b * (y + 0.5);
    }
  }
  ASSERT_GT(sum, 0.0);
  EXPECT_NEAR(sx / sum, kWidth / 2.0, 0.25);
  EXPECT_NEAR(sy / sum, kHeight / 2.0, 0.25);
  EXPECT_GT(brightness(image, kWidth / 2, kHeight / 2), 600);
  EXPECT_EQ(brightness(image, 0, 0), 0) << "dark away from the sprite";
  EXPECT_EQ(brightness(image, kWidth - 1, kHeight - 1), 0);
}

TEST(Renderer, AParticleUpAndRightLandsUpAndRight) {
  Renderer renderer(kWidth, kHeight, black());
  const ParticlePool pool = pool_of({{{2, 1, 0}, {1, 1, 1, 1}, 0.5f}});
  const Image image = draw(renderer, {{&pool, BlendMode::additive}});
  // x = 2 m at 10 m with a 45 degree vertical field: 2 / (10 tan 22.5) of the half-height
  // is 0.4828 half-heights = 11.59 px right of centre; y = 1 m, 5.79 px above it.
  const double ppm = 0.5 * kHeight / (10.0 * 0.41421356);
  EXPECT_GT(brightness(image, static_cast<int>(kWidth / 2.0 + 2 * ppm), static_cast<int>(kHeight / 2.0 - ppm)), 300);
  EXPECT_EQ(brightness(image, static_cast<int>(kWidth / 2.0 - 2 * ppm), static_cast<int>(kHeight / 2.0 - ppm)), 0);
}

TEST(Renderer, ASpriteTwiceAsFarCoversAQuarterOfThePixels) {
  Renderer renderer(200, 200, black());
  const ParticlePool near = pool_of({{{0, 0, 5}, {1, 1, 1, 1}, 0.5f}});  // 5 m from the eye
  const ParticlePool far = pool_of({{{0, 0, 0}, {1, 1, 1, 1}, 1.0f}});   // 10 m, twice the size
  const ParticlePool farther = pool_of({{{0, 0, 0}, {1, 1, 1, 1}, 0.5f}});
  const int a = lit_pixels(draw(renderer, {{&near, BlendMode::additive}}));
  const int b = lit_pixels(draw(renderer, {{&far, BlendMode::additive}}));
  const int c = lit_pixels(draw(renderer, {{&farther, BlendMode::additive}}));
  EXPECT_NEAR(static_cast<double>(a) / b, 1.0, 0.1) << "size over distance is what counts";
  EXPECT_NEAR(static_cast<double>(a) / c, 4.0, 0.6);
}

TEST(Renderer, AdditiveSpritesBrightenWhereTheyOverlap) {
  Renderer renderer(kWidth, kHeight, black());
  // Sprites 29 px across: at the pixel nearest their centre the falloff is within 0.2% of 1.
  const ParticlePool one = pool_of({{{0, 0, 0}, {0.3f, 0.3f, 0.3f, 1}, 5.0f}});
  const ParticlePool two = pool_of({{{0, 0, 0}, {0.3f, 0.3f, 0.3f, 1}, 5.0f}, {{0, 0, 0}, {0.3f, 0.3f, 0.3f, 1}, 5.0f}});
  const int single = brightness(draw(renderer, {{&one, BlendMode::additive}}), kWidth / 2, kHeight / 2);
  const int both = brightness(draw(renderer, {{&two, BlendMode::additive}}), kWidth / 2, kHeight / 2);
  EXPECT_NEAR(both, 2 * single, 6);
  // Alpha blending of the same two is no brighter than one opaque sprite.
  const int alpha = brightness(draw(renderer, {{&two, BlendMode::alpha}}), kWidth / 2, kHeight / 2);
  EXPECT_NEAR(alpha, single, 3);
}

TEST(Renderer, AlphaSpritesAreDrawnBackToFrontWhateverTheirOrder) {
  Renderer renderer(kWidth, kHeight, black());
  const Sprite red{{0, 0, 2}, {1, 0, 0, 1}, 1.0f};    // 8 m from the eye
  const Sprite blue{{0, 0, -2}, {0, 0, 1, 1}, 1.2f};  // 12 m, behind it, the same size on screen
  for (const auto& sprites : {std::vector<Sprite>{red, blue}, std::vector<Sprite>{blue, red}}) {
    const ParticlePool pool = pool_of(sprites);
    const Image image = draw(renderer, {{&pool, BlendMode::alpha}});
    const std::uint8_t* centre = image.pixel(kWidth / 2, kHeight / 2);
    EXPECT_GT(centre[0], 200);
    EXPECT_LT(centre[2], 30) << "the far blue sprite must be hidden behind the near red one";
  }
  // Across layers too: the sort spans every alpha layer.
  const ParticlePool near = pool_of({red}), far = pool_of({blue});
  const Image image = draw(renderer, {{&near, BlendMode::alpha}, {&far, BlendMode::alpha}});
  EXPECT_LT(image.pixel(kWidth / 2, kHeight / 2)[2], 30);
}

TEST(Renderer, HalfTransparentSpritesLetWhatIsBehindShowThrough) {
  Renderer renderer(kWidth, kHeight, black());
  // Big sprites, so that the falloff at the centre pixel is 1 to within 0.2%.
  const ParticlePool pool = pool_of({{{0, 0, -2}, {0, 0, 1, 1}, 7.5f}, {{0, 0, 2}, {1, 0, 0, 0.5f}, 5.0f}});
  const Image image = draw(renderer, {{&pool, BlendMode::alpha}});
  const std::uint8_t* centre = image.pixel(kWidth / 2, kHeight / 2);
  // Premultiplied "over": red 0.5 over blue gives (0.5, 0, 0.5) at the centre.
  EXPECT_NEAR(centre[0], 128, 2);
  EXPECT_NEAR(centre[2], 128, 2);
}

TEST(Renderer, SpringsAreDrawnAsLinesBetweenTheirParticles) {
  Renderer renderer(kWidth, kHeight, black());
  ParticlePool pool = pool_of({{{-3, 0, 0}, {1, 1, 1, 1}, 0.01f}, {{3, 0, 0}, {1, 1, 1, 1}, 0.01f}});
  const SpringSet springs({DampedSpring{0, 1, 6.0f, 1.0f, 0.0f}}, 2);
  EXPECT_EQ(brightness(draw(renderer, {{&pool, BlendMode::alpha}}), kWidth / 2, kHeight / 2), 0);
  const Image image = draw(renderer, {{&pool, BlendMode::alpha, &springs}});
  int on_line = 0;
  for (int y = kHeight / 2 - 1; y <= kHeight / 2; ++y) on_line = std::max(on_line, brightness(image, kWidth / 2, y));
  EXPECT_GT(on_line, 300);
  EXPECT_EQ(brightness(image, kWidth / 2, 2), 0);
}

TEST(Renderer, AGroundPlaneShowsFaintlyBelowTheHorizon) {
  Renderer renderer(kWidth, kHeight, black());
  const std::array<Plane, 1> ground = {Plane{{0, -2, 0}, {0, 1, 0}}};
  const Image image = draw(renderer, {}, ground);
  const int below = brightness(image, kWidth / 2, kHeight - 2);
  EXPECT_GT(below, 0);
  EXPECT_LT(below, 3 * 110) << "faint";
  EXPECT_EQ(brightness(image, kWidth / 2, 1), 0) << "nothing above the horizon";
  // Seen from below, a plane is not drawn: planes are one-sided.
  const std::array<Plane, 1> above = {Plane{{0, 2, 0}, {0, 1, 0}}};
  EXPECT_EQ(lit_pixels(draw(renderer, {}, above)), 0);
}

TEST(Renderer, TheBackgroundFillsTheFrame) {
  RenderStyle style;
  style.background = {0.2f, 0.4f, 0.6f};
  style.quality = RenderQuality::draft;
  Renderer renderer(8, 8, style);
  const Image image = renderer.render(RenderScene{front_camera(), {}, {}});
  EXPECT_NEAR(image.pixel(3, 3)[0], 51, 1);
  EXPECT_NEAR(image.pixel(3, 3)[1], 102, 1);
  EXPECT_NEAR(image.pixel(3, 3)[2], 153, 1);
}

TEST(Renderer, FramesAreTheSameAtAnyThreadCount) {
  // Enough alpha sprites that the sort splits across tasks.
  std::vector<Sprite> sprites;
  for (int i = 0; i < 50000; ++i) {
    const float t = static_cast<float>(i);
    sprites.push_back({{std::sin(t) * 4.0f, std::cos(1.3f * t) * 3.0f, std::sin(0.7f * t) * 5.0f},
                       {0.5f + 0.5f * std::sin(t), 0.5f, 0.5f + 0.5f * std::cos(t), 0.3f},
                       0.2f});
  }
  const ParticlePool pool = pool_of(sprites);
  Renderer renderer(96, 64, black());
  const std::vector<SpriteLayer> layers = {{&pool, BlendMode::alpha}};
  std::vector<std::uint8_t> one, four;
  tbb::task_arena(1).execute([&] { one = draw(renderer, layers).rgb; });
  tbb::task_arena(4).execute([&] { four = draw(renderer, layers).rgb; });
  EXPECT_EQ(one, four);
}

TEST(Renderer, RefusesAnImpossibleSize) {
  EXPECT_THROW(Renderer(0, 10), RenderError);
  EXPECT_THROW(Renderer(10, kMaxImageSide + 1), RenderError);
}

}  // namespace
}  // namespace plume
