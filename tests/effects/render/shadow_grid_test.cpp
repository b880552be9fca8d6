// The light-space density grid against Beer-Lambert: a lone sprite is unshadowed, a
// sprite behind a dense puff (seen from the light) is darker than one in front, a uniform
// slab's transmittance falls as exp(-sigma n s) within one cell, and the transmittances
// are bit for bit the same at 1, 2 and 7 threads.
#include "effects/render/shadow_grid.hpp"
#include "tests/effects/render/scatter.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace plume {
namespace {

// Columns of a cloud of particles; every one of size `size` and opacity `alpha`
// unless set otherwise.
struct Cloud {
  std::vector<float> x, y, z, size, alpha, transmittance;
  void add(float px, float py, float pz, float d, float a) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    size.push_back(d);
    alpha.push_back(a);
  }
  ShadowCasters casters() {
    transmittance.assign(x.size(), -1.0f);
    return ShadowCasters{x.size(), x.data(), y.data(), z.data(), size.data(), alpha.data(), 0.1f, transmittance.data()};
  }
};

using testing_support::scatter;

const Vec3f kFromAbove{0.0f, 1.0f, 0.0f};  // towards the light: straight up

std::vector<float> shadows(Cloud& cloud, const Vec3f& towards, float opacity = 1.0f) {
  const ShadowCasters layer = cloud.casters();
  ShadowGrid grid;
  grid.transmittance({&layer, 1}, towards, opacity);
  return cloud.transmittance;
}

TEST(ShadowGrid, ALoneParticleIsUnshadowed) {
  Cloud cloud;
  cloud.add(1.0f, 2.0f, 3.0f, 0.5f, 1.0f);
  EXPECT_EQ(shadows(cloud, kFromAbove)[0], 1.0f);
}

TEST(ShadowGrid, AParticleBehindADensePuffIsDarkerThanOneInFront) {
  // 400 opaque sprites 0.3 m across within 0.5 m of the origin; probes 3 m above (towards
  // the light) and 3 m below, in the puff's column.
  Cloud cloud;
  for (std::uint32_t i = 0; i < 400; ++i) {
    cloud.add(0.5f * scatter(3 * i), 0.5f * scatter(3 * i + 1), 0.5f * scatter(3 * i + 2), 0.3f, 1.0f);
  }
  cloud.add(0.0f, 3.0f, 0.0f, 0.3f, 1.0f);
  cloud.add(0.0f, -3.0f, 0.0f, 0.3f, 1.0f);
  for (const Vec3f& towards : {kFromAbove, Vec3f(0.0f, 2.0f, 0.0f)}) {
    const std::vector<float> t = shadows(cloud, towards);
    const float in_front = t[400], behind = t[401];
    EXPECT_EQ(in_front, 1.0f);
    EXPECT_LT(behind, 0.2f);  // 400 x 0.07 m^2 over a puff about 1 m across: tau of order 10
  }
  // With the light from below, the other way round.
  const std::vector<float> t = shadows(cloud, -kFromAbove);
  EXPECT_LT(t[400], 0.2f);
  EXPECT_EQ(t[401], 1.0f);
}

TEST(ShadowGrid, AUniformSlabFollowsBeerLambertWithinOneCell) {
  // A slab of 32 x 32 columns of 32 sprites, spacing h, at the centres of the grid's cells
  // (two see-through markers fix the box to [0, 32 h]^3), lit from above: number density
  // n = 1 / h^3, cross-section sigma = alpha pi d^2 / 4. A sprite at depth s below the top
  // face has T = exp(-k sigma n s) up to one cell, h, of depth.
  constexpr int kSide = 32;
  constexpr float h = 0.1f, d = 0.05f, alpha = 0.5f, k = 1.5f;
  Cloud cloud;
  for (int i = 0; i < kSide; ++i) {
    for (int j = 0; j < kSide; ++j) {
      for (int l = 0; l < kSide; ++l) cloud.add((i + 0.5f) * h, (l + 0.5f) * h, (j + 0.5f) * h, d, alpha);
    }
  }
  cloud.add(0.0f, 0.0f, 0.0f, d, 0.0f);
  cloud.add(kSide * h, kSide * h, kSide * h, d, 0.0f);
  const std::vector<float> t = shadows(cloud, kFromAbove, k);
  const float sigma = alpha * std::numbers::pi_v<float> * d * d / 4.0f;
  const float n = 1.0f / (h * h * h);
  const float tau_per_cell = k * sigma * n * h;
  ASSERT_GT(kSide * tau_per_cell, 2.0f);  // deep enough that the fall is not linear
  for (std::size_t p = 0; p + 2 < cloud.x.size(); ++p) {
    const float s = kSide * h - cloud.y[p];
    const float tau = -std::log(t[p]);
    ASSERT_NEAR(tau, k * sigma * n * s, tau_per_cell) << "sprite " << p << " at depth " << s;
  }
}

TEST(ShadowGrid, TransmittancesAreTheSameAtAnyThreadCount) {
  // Enough particles for five chunks, in two layers, lit from a slant.
  Cloud smoke, steam;
  for (std::uint32_t i = 0; i < 15000; ++i) {
    smoke.add(2.0f * scatter(5 * i), 3.0f * scatter(5 * i + 1), scatter(5 * i + 2), 0.2f + 0.1f * scatter(5 * i + 3),
              0.5f + 0.4f * scatter(5 * i + 4));
  }
  for (std::uint32_t i = 0; i < 6000; ++i) steam.add(scatter(7 * i), 2.0f + scatter(7 * i + 1), scatter(7 * i + 2), 0.3f, 0.3f);
  const Vec3f towards(-0.35f, 0.8f, 0.5f);
  std::vector<std::vector<float>> results;
  for (const int threads : {1, 2, 7}) {
    const std::array<ShadowCasters, 2> layers = {smoke.casters(), steam.casters()};
    ShadowGrid grid;
    tbb::task_arena(threads).execute([&] { grid.transmittance(layers, towards, 1.0f); });
    std::vector<float> both = smoke.transmittance;
    both.insert(both.end(), steam.transmittance.begin(), steam.transmittance.end());
    results.push_back(both);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
  float darkest = 1.0f;
  for (const float t : results[0]) darkest = std::min(darkest, t);
  EXPECT_LT(darkest, 0.5f);  // the cloud does shadow itself
}

}  // namespace
}  // namespace plume
