// Soft particles: a sprite that meets a ground plane fades as its height over the plane
// over its radius, so it goes to nothing at the ground line instead of being cut there;
// sprites under the soft radius stay whole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"

namespace plume {
namespace {

constexpr int kSide = 64;

using testing_support::front_camera;

// A white additive sprite `size` across, centred on the ground line y = 0, at draft
// quality so the pixels are its light.
Image sprite_on_ground(bool soft, float size = 4.0f) {
  ParticlePool pool(PoolDescription{1, ColumnGroup::colour | ColumnGroup::size});
  pool.spawn(1);
  for (const Attribute a : {Attribute::px, Attribute::py, Attribute::pz}) pool.column(a)[0] = 0.0f;
  for (const Attribute a : {Attribute::red, Attribute::green, Attribute::blue, Attribute::alpha}) pool.column(a)[0] = 1.0f;
  pool.column(Attribute::size)[0] = size;
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;
  style.soft_particles = soft;
  Renderer renderer(kSide, kSide, style);
  const std::vector<ParticleView> layers = {pool_view(pool, BlendMode::additive)};
  const std::vector<PlaneView> grounds = {PlaneView{{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}}};
  return renderer.render(RenderScene{front_camera(), layers, grounds});
}

TEST(SoftParticles, ASpriteOnTheGroundFadesToZeroAtTheGroundLine) {
  const Image hard = sprite_on_ground(false);
  const Image soft = sprite_on_ground(true);
  // The ground line is the image's middle row boundary; a pixel row's height over the
  // ground, in metres, is its distance from that line times 10 m / pixels_per_metre.
  const double pixels_per_metre = kSide / (2.0 * std::tan(22.5 * 3.14159265358979 / 180.0));
  const double metres_per_pixel = 10.0 / pixels_per_metre;
  const double radius = 2.0;
  const int x = kSide / 2;
  ASSERT_GT(hard.pixel(x, kSide / 2 - 1)[0], 200);  // cut hard at the line without the fade
  for (int y = 0; y < kSide; ++y) {
    const double height = (kSide / 2 - (y + 0.5)) * metres_per_pixel;
    const double fade = std::clamp(height / radius, 0.0, 1.0);
    EXPECT_NEAR(soft.pixel(x, y)[0], fade * hard.pixel(x, y)[0], 1.5) << "row " << y;
  }
  // Along the whole ground line, and everywhere below it, no light.
  for (int column = 0; column < kSide; ++column) {
    EXPECT_LE(soft.pixel(column, kSide / 2 - 1)[0], 10) << column;
    for (int y = kSide / 2; y < kSide; ++y) ASSERT_EQ(soft.pixel(column, y)[0], 0) << column << "," << y;
  }
}

TEST(SoftParticles, SpritesSmallerThanTheSoftRadiusStayWhole) {
  // 0.15 m across, under RenderStyle's soft radius of 0.1 m: settled snow, not a puff.
  EXPECT_EQ(sprite_on_ground(true, 0.15f).rgb, sprite_on_ground(false, 0.15f).rgb);
  EXPECT_GT(sprite_on_ground(true, 0.15f).pixel(kSide / 2, kSide / 2)[0], 0);  // lit below the line too
}

}  // namespace
}  // namespace plume
