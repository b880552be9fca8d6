// Motion blur: a frame drawn as N samples is their mean. A particle moving horizontally
// smears over the pixels its motion covers during the shutter: along its row each pixel's
// light is the mean over the samples of the sprite's profile (1 - r^2)^2 at that pixel, the
// light in all is the unblurred sprite's, and the smear reaches from the first sample's
// rim to the last's; a scene that does not move is drawn byte for byte as without blur.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/render/view_transform.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"

namespace plume {
namespace {

constexpr int kSide = 96;
constexpr int kSamples = 8;
constexpr float kSize = 0.6f;  // m, some 9 pixels across at the origin

using testing_support::front_camera;

Eigen::Vector2d image_point(const ViewTransform& view, const Vec3f& p) {
  const Eigen::Vector4f clip = view.view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  return {(0.5 * clip.x() / clip.w() + 0.5) * kSide, (0.5 - 0.5 * clip.y() / clip.w()) * kSide};
}

struct OneParticle {
  ParticlePool pool{PoolDescription{1, ColumnGroup::colour | ColumnGroup::size}};
  ParticleView view;
  explicit OneParticle(float x, BlendMode blend = BlendMode::additive) {
    pool.spawn(1);
    pool.column(Attribute::px)[0] = x;
    pool.column(Attribute::py)[0] = 0.0f;
    pool.column(Attribute::pz)[0] = 0.0f;
    for (const Attribute c : {Attribute::red, Attribute::green, Attribute::blue, Attribute::alpha}) {
      pool.column(c)[0] = 1.0f;
    }
    pool.column(Attribute::size)[0] = kSize;
    view = pool_view(pool, blend);
  }
  [[nodiscard]] RenderScene scene(std::span<const PlaneView> grounds = {}) const {
    return {front_camera(), {&view, 1}, grounds};
  }
};

RenderStyle dark(RenderQuality quality) {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = quality;
  return style;
}

// Sample k of a frame in which the particle moves from x0 to x1: after (k + 1) / N of it.
float sample_x(int k, float x0, float x1) {
  return x0 + (x1 - x0) * static_cast<float>(k + 1) / static_cast<float>(kSamples);
}

Image blurred(Renderer& renderer, float x0, float x1) {
  const Image* image = nullptr;
  for (int k = 0; k < kSamples; ++k) {
    const OneParticle p(sample_x(k, x0, x1));
    image = renderer.render_sample(p.scene(), k, kSamples);
    if (k + 1 < kSamples) {
      EXPECT_EQ(image, nullptr);
    }
  }
  return *image;
}

double light(const Image& image) {
  double sum = 0.0;
  for (const std::uint8_t v : image.rgb) sum += v;
  return sum;
}

TEST(MotionBlur, AMovingParticleSmearsOverThePixelsItsMotionCovers) {
  Renderer renderer(kSide, kSide, dark(RenderQuality::draft));
  const float x0 = -1.5f, x1 = 1.5f;  // 3 m in the frame, some 45 pixels
  const Image image = blurred(renderer, x0, x1);
  const Image still = renderer.render(OneParticle(x1).scene());
  const ViewTransform view = view_transform(front_camera(), kSide, kSide);
  const double pixels_per_metre = (image_point(view, {1, 0, 0}) - image_point(view, {0, 0, 0})).norm();
  const double radius = 0.5 * kSize * pixels_per_metre;

  // Along the particle's row: the mean of the samples' profiles, (1 - (dx / R)^2)^2.
  const Eigen::Vector2d centre = image_point(view, {0, 0, 0});
  const int row = static_cast<int>(std::floor(centre.y()));
  const double dy = row + 0.5 - centre.y();
  double worst = 0.0;
  for (int x = 0; x < kSide; ++x) {
    double expected = 0.0;
    for (int k = 0; k < kSamples; ++k) {
      const double dx = x + 0.5 - image_point(view, {sample_x(k, x0, x1), 0, 0}).x();
      const double r2 = (dx * dx + dy * dy) / (radius * radius);
      if (r2 < 1.0) expected += (1.0 - r2) * (1.0 - r2) / kSamples;
    }
    worst = std::max(worst, std::abs(image.pixel(x, row)[0] / 255.0 - expected));
  }
  EXPECT_LT(worst, 0.05);
  // The smear spans the path: lit from the first sample's rim to the last's.
  const double first = image_point(view, {sample_x(0, x0, x1), 0, 0}).x();
  const double last = image_point(view, {x1, 0, 0}).x();
  int lit_left = kSide, lit_right = -1;
  for (int x = 0; x < kSide; ++x) {
    if (image.pixel(x, row)[0] > 0) lit_left = std::min(lit_left, x), lit_right = std::max(lit_right, x);
  }
  EXPECT_NEAR(lit_left + 0.5, first - radius, 1.5);
  EXPECT_NEAR(lit_right + 0.5, last + radius, 1.5);
  // A box shutter moves light about without adding any: the unblurred sprite's total.
  EXPECT_NEAR(light(image) / light(still), 1.0, 0.03);
}

TEST(MotionBlur, AStaticSceneIsDrawnAsWithoutBlur) {
  const std::array<PlaneView, 1> ground = {PlaneView{{0.0f, -1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}};
  for (const RenderQuality quality : {RenderQuality::draft, RenderQuality::final}) {
    const OneParticle bright(0.3f), smoke(-0.4f, BlendMode::alpha);
    const std::array<ParticleView, 2> layers = {bright.view, smoke.view};
    const RenderScene scene{front_camera(), layers, ground};
    // One renderer at a time: each has its own context, current from its creation.
    const std::vector<std::uint8_t> expected = Renderer(kSide, kSide, dark(quality)).render(scene).rgb;
    Renderer blur(kSide, kSide, dark(quality));
    const Image* image = nullptr;
    for (int k = 0; k < 4; ++k) image = blur.render_sample(scene, k, 4);
    ASSERT_NE(image, nullptr);
    EXPECT_EQ(image->rgb, expected) << (quality == RenderQuality::final ? "final" : "draft");
    // And the renderer draws unblurred frames as before after blurred ones.
    EXPECT_EQ(blur.render(scene).rgb, expected);
  }
}

}  // namespace
}  // namespace plume
