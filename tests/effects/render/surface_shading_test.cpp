// Spring meshes and colliders drawn as lit surfaces, against what projection and Lambert's law
// predict: a flat cloth facing the camera covers exactly the pixels inside its projected
// corners, and its shade is the cosine of the light's angle to its normal; a sphere collider
// covers the disc its silhouette projects to, lit on the side the light comes from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "effects/render/renderer.hpp"
#include "effects/render/view_transform.hpp"
#include "effects/world/collider_mesh.hpp"

namespace plume {
namespace {

constexpr int kSide = 64;

Camera camera_at(float z) {
  Camera camera;
  camera.eye = {0.0f, 0.0f, z};
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.up = {0.0f, 1.0f, 0.0f};
  camera.fov_degrees = 45.0f;
  return camera;
}

// A white n x n cloth in the plane z = 0 spanning [-h, h]^2, with row, column and shear springs.
struct FlatCloth {
  std::vector<float> x, y, z, red, green, blue, alpha, size;
  std::vector<std::uint32_t> springs;
  FlatCloth(int n, float h) {
    const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * n + i); };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        x.push_back(-h + 2.0f * h * static_cast<float>(i) / static_cast<float>(n - 1));
        y.push_back(-h + 2.0f * h * static_cast<float>(j) / static_cast<float>(n - 1));
        z.push_back(0.0f);
        if (i + 1 < n) springs.insert(springs.end(), {at(i, j), at(i + 1, j)});
        if (j + 1 < n) springs.insert(springs.end(), {at(i, j), at(i, j + 1)});
        if (i + 1 < n && j + 1 < n) {
          springs.insert(springs.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j), at(i, j + 1)});
        }
      }
    }
    const std::size_t count = x.size();
    red.assign(count, 1.0f);
    green.assign(count, 1.0f);
    blue.assign(count, 1.0f);
    alpha.assign(count, 1.0f);
    size.assign(count, 0.01f);
  }
  [[nodiscard]] ParticleView view() const {
    ParticleView v;
    v.count = x.size();
    v.x = x;
    v.y = y;
    v.z = z;
    v.red = red;
    v.green = green;
    v.blue = blue;
    v.alpha = alpha;
    v.size = size;
    v.springs = springs;
    return v;
  }
};

// Draft quality: pixels are the shade itself, with no tone map on the way out.
RenderStyle unlit_black() {
  RenderStyle style;
  style.background = {0.0f, 0.0f, 0.0f};
  style.quality = RenderQuality::draft;
  style.specular = 0.0f;
  style.translucency = 0.0f;
  return style;
}

// Where a point lands, in pixels from the image's top-left corner.
std::array<float, 2> pixel_of(const ViewTransform& view, float x, float y) {
  const Eigen::Vector4f clip = view.view_projection * Eigen::Vector4f(x, y, 0.0f, 1.0f);
  return {(clip.x() / clip.w() + 1.0f) * 0.5f * kSide, (1.0f - clip.y() / clip.w()) * 0.5f * kSide};
}

int brightness(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] + p[1] + p[2];
}

TEST(SurfaceShading, AFlatClothFacingTheCameraCoversThePixelsItsCornersProjectTo) {
  const FlatCloth cloth(5, 2.0f);
  const ParticleView layers[] = {cloth.view()};
  Renderer renderer(kSide, kSide, unlit_black());
  const Camera camera = camera_at(10.0f);
  const Image image = renderer.render(RenderScene{camera, layers, {}});
  const ViewTransform view = view_transform(camera, kSide, kSide);
  const auto low = pixel_of(view, -2.0f, 2.0f), high = pixel_of(view, 2.0f, -2.0f);  // top-left, bottom-right
  ASSERT_GT(high[0] - low[0], 20.0f) << "a cloth of some size on the image";
  int inside = 0, outside = 0;
  for (int py = 0; py < kSide; ++py) {
    for (int px = 0; px < kSide; ++px) {
      const float cx = static_cast<float>(px) + 0.5f, cy = static_cast<float>(py) + 0.5f;
      const bool in = cx > low[0] + 1 && cx < high[0] - 1 && cy > low[1] + 1 && cy < high[1] - 1;
      const bool out = cx < low[0] - 1 || cx > high[0] + 1 || cy < low[1] - 1 || cy > high[1] + 1;
      if (in) {
        ++inside;
        EXPECT_GT(brightness(image, px, py), 0) << px << ", " << py << " is inside the cloth";
      } else if (out) {
        ++outside;
        EXPECT_EQ(brightness(image, px, py), 0) << px << ", " << py << " is outside the cloth";
      }
    }
  }
  EXPECT_GT(inside, 400);
  EXPECT_GT(outside, 1000);
}

// The centre's shade with the light `degrees` off the cloth's normal, towards +x.
int shade_at(float degrees, float eye_z) {
  const FlatCloth cloth(3, 2.0f);
  const ParticleView layers[] = {cloth.view()};
  RenderStyle style = unlit_black();
  style.ambient = 0.0f;
  const float a = degrees * std::numbers::pi_v<float> / 180.0f;
  style.light_direction = {std::sin(a), 0.0f, std::cos(a)};
  Renderer renderer(kSide, kSide, style);
  return renderer.render(RenderScene{camera_at(eye_z), layers, {}}).pixel(kSide / 2, kSide / 2)[0];
}

TEST(SurfaceShading, ItsShadeIsTheCosineOfTheLightsAngleToItsNormal) {
  const int full = shade_at(0.0f, 10.0f);
  EXPECT_GE(full, 254);
  for (const float degrees : {30.0f, 60.0f, 80.0f}) {
    const double expected = 255.0 * std::cos(degrees * std::numbers::pi / 180.0);
    EXPECT_NEAR(shade_at(degrees, 10.0f), expected, 1.5) << degrees << " degrees";
  }
  EXPECT_EQ(shade_at(120.0f, 10.0f), 0) << "lit from behind, without translucency, the side seen is dark";
  // Both sides shade alike: seen from behind, lit from behind.
  EXPECT_EQ(shade_at(180.0f, -10.0f), full);
}

TEST(SurfaceShading, ASphereColliderCoversTheDiscItsSilhouetteProjectsToLitOnTheLightsSide) {
  Collider rock;
  rock.shape = SolidSphere{{0.0f, 0.0f, 0.0f}, 1.0f};
  std::vector<float> positions;
  std::vector<std::uint32_t> triangles;
  collider_mesh(rock, positions, triangles);
  const ColliderView colliders[] = {{"rock", positions, triangles}};
  RenderStyle style = unlit_black();
  style.ambient = 0.0f;
  style.light_direction = {1.0f, 0.0f, 0.0f};  // from +x: the right half lit
  Renderer renderer(kSide, kSide, style);
  RenderScene scene{camera_at(10.0f), {}, {}};
  scene.colliders = colliders;
  const Image image = renderer.render(scene);
  // Seen from 10 m, a unit sphere's silhouette is a cone of half-angle asin(1 / 10): on the
  // image a disc of radius tan(that) / tan(fov / 2) half-widths.
  const float radius = std::tan(std::asin(0.1f)) / std::tan(22.5f * std::numbers::pi_v<float> / 180.0f) * kSide / 2;
  ASSERT_GT(radius, 6.0f);
  int lit = 0, dark = 0;
  for (int py = 0; py < kSide; ++py) {
    for (int px = 0; px < kSide; ++px) {
      const float dx = static_cast<float>(px) + 0.5f - kSide / 2, dy = static_cast<float>(py) + 0.5f - kSide / 2;
      const float r = std::sqrt(dx * dx + dy * dy);
      if (r > radius + 1.0f) {
        EXPECT_EQ(brightness(image, px, py), 0) << px << ", " << py << " is off the sphere";
      }
      // Inside the tessellated disc (24 segments: its edge dips 1 % inside the true one),
      // the side towards the light shows, the other is dark.
      if (r < 0.95f * radius - 1.0f && std::abs(dx) > 0.3f * radius) {
        if (dx > 0.0f) {
          ++lit;
          EXPECT_GT(brightness(image, px, py), 0) << px << ", " << py << " faces the light";
        } else {
          ++dark;
          EXPECT_EQ(brightness(image, px, py), 0) << px << ", " << py << " faces away from it";
        }
      }
    }
  }
  EXPECT_GT(lit, 20);
  EXPECT_GT(dark, 20);
}

}  // namespace
}  // namespace plume
