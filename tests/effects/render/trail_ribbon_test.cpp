// Trails: a particle moving along a straight line leaves a ribbon that lies along the line
// behind it, as wide as the trail near the head, brightest near the head and fading away,
// and about as long as the frames its history covers; trails follow particles by id when
// their slots move; a frame only observed (simulated, not drawn) gives the frames after it
// the same trails as one drawn.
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

constexpr int kSide = 128;
constexpr float kStep = 0.5f;       // m a frame, along +x
constexpr float kStartX = -3.0f;
constexpr float kY = 0.4f;
constexpr int kFrames = 12;
constexpr std::uint32_t kLength = 8;  // points: 7 frames back
constexpr float kWidth = 0.5f;

using testing_support::front_camera;

Eigen::Vector2d image_point(const ViewTransform& view, const Vec3f& p) {
  const Eigen::Vector4f clip = view.view_projection * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  return {(0.5 * clip.x() / clip.w() + 0.5) * kSide, (0.5 - 0.5 * clip.y() / clip.w()) * kSide};
}

RenderStyle dark_draft() {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;  // the light as it is
  return style;
}

// Particles of a white additive layer at the given x (y = kY), with the given ids.
struct Frame {
  ParticlePool pool{PoolDescription{4, ColumnGroup::colour | ColumnGroup::size}};
  Frame(const std::vector<float>& xs, const std::vector<std::uint64_t>& ids, std::uint32_t length) {
    pool.spawn(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      pool.column(Attribute::px)[i] = xs[i];
      pool.column(Attribute::py)[i] = kY + static_cast<float>(ids[i]);
      pool.column(Attribute::pz)[i] = 0.0f;
      for (const Attribute c : {Attribute::red, Attribute::green, Attribute::blue, Attribute::alpha}) {
        pool.column(c)[i] = 1.0f;
      }
      pool.column(Attribute::size)[i] = 0.1f;
      pool.serial()[i] = ids[i];
    }
    view = pool_view(pool, BlendMode::additive);
    view.trail = TrailLook{length, kWidth, 1.0f};
  }
  ParticleView view;
  [[nodiscard]] RenderScene scene() const { return {front_camera(), {&view, 1}, {}}; }
};

float x_at(int frame) { return kStartX + kStep * static_cast<float>(frame); }

Image line_after(int frames, std::uint32_t length) {
  Renderer renderer(kSide, kSide, dark_draft());
  Image image(kSide, kSide);
  for (int f = 0; f < frames; ++f) image = renderer.render(Frame({x_at(f)}, {0}, length).scene());
  return image;
}

TEST(TrailRibbon, AStraightPathLeavesARibbonBehindTheHeadFadingAlongTheLine) {
  const Image image = line_after(kFrames, kLength);
  const ViewTransform view = view_transform(front_camera(), kSide, kSide);
  const Eigen::Vector2d head = image_point(view, {x_at(kFrames - 1), kY, 0.0f});
  const Eigen::Vector2d tail = image_point(view, {x_at(kFrames - static_cast<int>(kLength)), kY, 0.0f});
  const double half_width = 0.5 * (image_point(view, {0, kWidth, 0}) - image_point(view, {0, 0, 0})).norm();
  ASSERT_GT(head.x() - tail.x(), 40.0);  // the history covers 7 frames, 3.5 m, some 54 pixels

  double leftmost = kSide;
  std::array<double, 3> thirds{};  // light in the thirds of [tail, head], from the head back
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      const double b = image.pixel(x, y)[0];
      if (b < 8) continue;
      const double px = x + 0.5, py = y + 0.5;
      // On the line, within the ribbon's width, behind the head and not beyond the tail.
      EXPECT_LE(std::abs(py - head.y()), half_width + 1.0) << x << ", " << y;
      EXPECT_GE(px, tail.x() - 1.0) << x << ", " << y;
      EXPECT_LE(px, head.x() + 2.0) << x << ", " << y;
      leftmost = std::min(leftmost, px);
      const double t = (head.x() - px) / (head.x() - tail.x());
      if (t >= 0.0 && t < 1.0) thirds[static_cast<std::size_t>(3.0 * t)] += b;
    }
  }
  // About as long as the history: it fades out only in its last tenth or so.
  EXPECT_LT(leftmost, tail.x() + 0.15 * (head.x() - tail.x()));
  // Brighter near the head: width and alpha both fall as (1 - t).
  EXPECT_GT(thirds[0], 1.5 * thirds[1]);
  EXPECT_GT(thirds[1], 1.5 * thirds[2]);
  EXPECT_GT(thirds[2], 0.0);

  // Without a trail only the sprite at the head is lit.
  const Image bare = line_after(kFrames, 0);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      if (bare.pixel(x, y)[0] >= 8) {
        EXPECT_LT(std::abs(x + 0.5 - head.x()), 3.0) << x;
      }
    }
  }
}

TEST(TrailRibbon, AYoungTrailIsAsLongAsTheFramesItHasLived) {
  const Image image = line_after(3, kLength);  // two frames of history: 1 m behind the head
  const ViewTransform view = view_transform(front_camera(), kSide, kSide);
  const Eigen::Vector2d oldest = image_point(view, {x_at(0), kY, 0.0f});
  double leftmost = kSide;
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      if (image.pixel(x, y)[0] >= 8) leftmost = std::min(leftmost, x + 0.5);
    }
  }
  EXPECT_NEAR(leftmost, oldest.x(), 1.5);
}

// The frames of two particles, ids 0 and 1 (a metre apart in y), moving along +x; with
// `swap`, they trade slots every other frame. One renderer at a time: each has its own
// context, current from its creation.
std::vector<std::vector<std::uint8_t>> two_particles(bool swap) {
  Renderer renderer(kSide, kSide, dark_draft());
  std::vector<std::vector<std::uint8_t>> frames;
  for (int f = 0; f < 6; ++f) {
    const float a = x_at(f), b = x_at(f) - 1.0f;
    const bool swapped = swap && f % 2 == 1;
    const Frame frame(swapped ? std::vector{b, a} : std::vector{a, b},
                      swapped ? std::vector<std::uint64_t>{1, 0} : std::vector<std::uint64_t>{0, 1}, kLength);
    frames.push_back(renderer.render(frame.scene()).rgb);
  }
  return frames;
}

TEST(TrailRibbon, TrailsFollowParticlesByIdWhenTheirSlotsMove) {
  EXPECT_EQ(two_particles(true), two_particles(false));
}

// The sixth frame, the five before it drawn or only observed.
std::vector<std::uint8_t> sixth_frame(bool draw_before) {
  Renderer renderer(kSide, kSide, dark_draft());
  for (int f = 0; f < 5; ++f) {
    const Frame frame({x_at(f)}, {0}, kLength);
    if (draw_before) {
      renderer.render(frame.scene());
    } else {
      renderer.observe(frame.scene());
    }
  }
  return renderer.render(Frame({x_at(5)}, {0}, kLength).scene()).rgb;
}

TEST(TrailRibbon, AnObservedFrameGivesTheTrailsOfADrawnOne) { EXPECT_EQ(sixth_frame(false), sixth_frame(true)); }

}  // namespace
}  // namespace plume
