// Sprites stretched along their velocity: the lit pixels of one stretched sprite lie along
// its velocity as the camera projects it (the principal axis of the lit set, weighted by
// light, within a few degrees of the projected streak), for additive and for sorted alpha
// layers; an unstretched sprite stays round.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/render/view_transform.hpp"
#include "effects/world/pool_view.hpp"
#include "tests/effects/render/front_camera.hpp"

namespace plume {
namespace {

constexpr int kSide = 128;

using testing_support::front_camera;

// Where a world point lands in the image, pixels from the top-left corner, y down.
Eigen::Vector2d image_point(const ViewTransform& view, const Vec3f& p) {
  const Eigen::Vector4f clip = view.view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  return {(0.5 * clip.x() / clip.w() + 0.5) * kSide, (0.5 - 0.5 * clip.y() / clip.w()) * kSide};
}

struct Shape {
  double axis_degrees;  // the principal axis of the lit pixels, in [0, 180), y down
  double elongation;    // the larger second moment over the smaller
};

Shape lit_shape(const Image& image) {
  double sum = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double b = image.pixel(x, y)[0];
      const double px = x + 0.5, py = y + 0.5;
      sum += b;
      sx += b * px;
      sy += b * py;
      sxx += b * px * px;
      syy += b * py * py;
      sxy += b * px * py;
    }
  }
  const double mx = sx / sum, my = sy / sum;
  const double cxx = sxx / sum - mx * mx, cyy = syy / sum - my * my, cxy = sxy / sum - mx * my;
  const double angle = 0.5 * std::atan2(2.0 * cxy, cxx - cyy) * 180.0 / std::numbers::pi;
  const double spread = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  const double mean = 0.5 * (cxx + cyy);
  return {angle < 0.0 ? angle + 180.0 : angle, (mean + spread) / (mean - spread)};
}

double axis_degrees(const Eigen::Vector2d& d) {
  const double angle = std::atan2(d.y(), d.x()) * 180.0 / std::numbers::pi;
  return angle < 0.0 ? angle + 180.0 : (angle >= 180.0 ? angle - 180.0 : angle);
}

// The smaller angle between two axes, degrees.
double between(double a, double b) {
  const double d = std::abs(a - b);
  return std::min(d, 180.0 - d);
}

Image draw_one(const Vec3f& position, const Vec3f& velocity, float stretch, BlendMode blend) {
  ParticlePool pool(PoolDescription{1, ColumnGroup::colour | ColumnGroup::size});
  pool.spawn(1);
  const Attribute at[] = {Attribute::px, Attribute::py, Attribute::pz, Attribute::vx, Attribute::vy, Attribute::vz};
  const float value[] = {position.x(), position.y(), position.z(), velocity.x(), velocity.y(), velocity.z()};
  for (int k = 0; k < 6; ++k) pool.column(at[k])[0] = value[k];
  for (const Attribute colour : {Attribute::red, Attribute::green, Attribute::blue, Attribute::alpha}) {
    pool.column(colour)[0] = 1.0f;
  }
  pool.column(Attribute::size)[0] = 0.25f;
  ParticleView view = pool_view(pool, blend);
  view.stretch = stretch;
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;  // the light as it is, no bloom around it
  Renderer renderer(kSide, kSide, style);
  const std::vector<ParticleView> layers = {view};
  return renderer.render(RenderScene{front_camera(), layers, {}});
}

TEST(StretchedSprite, ItsLitPixelsLineUpWithTheProjectedVelocity) {
  const ViewTransform view = view_transform(front_camera(), kSide, kSide);
  const Vec3f position(0.3f, -0.2f, 0.0f);
  const float stretch = 0.4f;
  for (const BlendMode blend : {BlendMode::additive, BlendMode::alpha}) {
    for (const Vec3f& velocity : {Vec3f(4.0f, 0.0f, 0.0f), Vec3f(3.0f, 2.0f, 0.0f), Vec3f(-1.0f, 4.0f, 3.0f),
                                  Vec3f(2.0f, -3.0f, -4.0f)}) {
      const Image image = draw_one(position, velocity, stretch, blend);
      const Eigen::Vector2d streak = image_point(view, position) - image_point(view, position - stretch * velocity);
      const Shape shape = lit_shape(image);
      EXPECT_LT(between(shape.axis_degrees, axis_degrees(streak)), 3.0) << velocity.transpose();
      EXPECT_GT(shape.elongation, 4.0) << velocity.transpose();
    }
  }
}

TEST(StretchedSprite, WithoutStretchASpriteStaysRound) {
  const Image image = draw_one({0.0f, 0.0f, 0.0f}, {4.0f, 2.0f, 0.0f}, 0.0f, BlendMode::additive);
  EXPECT_LT(lit_shape(image).elongation, 1.1);
}

}  // namespace
}  // namespace plume
