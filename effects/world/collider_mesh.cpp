#include "effects/world/collider_mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace plume {
namespace {

constexpr int kSegments = 24;  // around a sphere's or capsule's axis
constexpr int kRings = 12;     // pole to pole, an even count so that the equator is a ring
constexpr std::size_t kMostSamples = 129;  // along each side of a height field

struct Mesh {
  std::vector<float>& positions;
  std::vector<std::uint32_t>& triangles;

  [[nodiscard]] std::uint32_t vertices() const { return static_cast<std::uint32_t>(positions.size() / 3); }
  void vertex(const Vec3f& p) { positions.insert(positions.end(), {p.x(), p.y(), p.z()}); }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { triangles.insert(triangles.end(), {a, b, c}); }
  // The quads between a (rows x columns) grid of vertices from `first`, row by row.
  void grid(std::uint32_t first, std::uint32_t rows, std::uint32_t columns) {
    for (std::uint32_t j = 0; j + 1 < rows; ++j) {
      for (std::uint32_t i = 0; i + 1 < columns; ++i) {
        const std::uint32_t a = first + j * columns + i, b = a + 1, c = a + columns, d = c + 1;
        triangle(a, b, d);
        triangle(a, d, c);
      }
    }
  }
};

// A sphere of radius r about the axis `up`, its upper half about `top` and its lower about
// `bottom`: the equator is meshed twice, once a ring of each, and the band between is a
// capsule's cylinder (nothing, for a sphere, where top = bottom).
void rounded(Mesh& mesh, const Vec3f& top, const Vec3f& bottom, const Vec3f& up, float r) {
  const Eigen::Matrix3f frame = Eigen::Quaternionf::FromTwoVectors(Vec3f::UnitZ(), up).toRotationMatrix();
  const std::uint32_t first = mesh.vertices();
  std::uint32_t rows = 0;
  for (int j = 0; j <= kRings; ++j) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(j) / kRings;
    for (const bool upper : {true, false}) {
      if ((upper && 2 * j > kRings) || (!upper && 2 * j < kRings)) continue;
      const Vec3f& centre = upper ? top : bottom;
      for (int i = 0; i <= kSegments; ++i) {
        const float around = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / kSegments;
        const Vec3f local(std::sin(polar) * std::cos(around), std::sin(polar) * std::sin(around), std::cos(polar));
        mesh.vertex(centre + r * (frame * local));
      }
      ++rows;
    }
  }
  mesh.grid(first, rows, kSegments + 1);
}

void box(Mesh& mesh, const SolidBox& b) {
  const std::uint32_t first = mesh.vertices();
  for (int k = 0; k < 8; ++k) {
    const Vec3f corner((k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f);
    mesh.vertex(b.centre + b.rotation * corner.cwiseProduct(b.half_extents));
  }
  // Each face as two triangles over its four corners, by the corners' bits.
  constexpr std::uint32_t kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                          {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : kFaces) {
    mesh.triangle(first + f[0], first + f[1], first + f[2]);
    mesh.triangle(first + f[0], first + f[2], first + f[3]);
  }
}

void height_field(Mesh& mesh, const HeightField& f) {
  const std::size_t step_x = std::max<std::size_t>(1, (f.columns - 1 + kMostSamples - 2) / (kMostSamples - 1));
  const std::size_t step_z = std::max<std::size_t>(1, (f.rows - 1 + kMostSamples - 2) / (kMostSamples - 1));
  const std::uint32_t first = mesh.vertices();
  std::uint32_t rows = 0, columns = 0;
  // Every k-th sample, and the last row and column whatever k leaves.
  for (std::size_t j = 0;; j = std::min(j + step_z, f.rows - 1)) {
    columns = 0;
    for (std::size_t i = 0;; i = std::min(i + step_x, f.columns - 1)) {
      const float x = f.origin.x() + f.size_x * static_cast<float>(i) / static_cast<float>(f.columns - 1);
      const float z = f.origin.z() + f.size_z * static_cast<float>(j) / static_cast<float>(f.rows - 1);
      mesh.vertex({x, f.origin.y() + f.height * (*f.grey)[j * f.columns + i], z});
      ++columns;
      if (i == f.columns - 1) break;
    }
    ++rows;
    if (j == f.rows - 1) break;
  }
  mesh.grid(first, rows, columns);
}

}  // namespace

std::array<float, 12> collider_pose(const ColliderShape& shape) noexcept {
  std::array<float, 12> pose{};
  const Vec3f c = centre(shape);
  std::copy(c.data(), c.data() + 3, pose.begin());
  const auto turn = [&](const Eigen::Matrix3f& r) { std::copy(r.data(), r.data() + 9, pose.begin() + 3); };
  if (const auto* b = std::get_if<SolidBox>(&shape)) turn(b->rotation);
  if (const auto* l = std::get_if<LevelSet>(&shape)) turn(l->rotation);
  if (const auto* capsule = std::get_if<SolidCapsule>(&shape)) {
    std::copy(capsule->a.data(), capsule->a.data() + 3, pose.begin() + 3);
    std::copy(capsule->b.data(), capsule->b.data() + 3, pose.begin() + 6);
  }
  return pose;
}

void collider_mesh(const Collider& collider, std::vector<float>& positions, std::vector<std::uint32_t>& triangles) {
  positions.clear();
  triangles.clear();
  if (collider.inside) return;
  Mesh mesh{positions, triangles};
  struct Shape {
    Mesh& mesh;
    void operator()(const SolidSphere& s) const { rounded(mesh, s.centre, s.centre, Vec3f::UnitY(), s.radius); }
    void operator()(const SolidBox& b) const { box(mesh, b); }
    void operator()(const SolidCapsule& c) const {
      const Vec3f axis = c.b - c.a;
      const Vec3f up = axis.norm() > 0.0f ? Vec3f(axis.normalized()) : Vec3f(Vec3f::UnitY());
      rounded(mesh, c.b, c.a, up, c.radius);
    }
    void operator()(const HeightField& f) const { height_field(mesh, f); }
    void operator()(const LevelSet&) const {}
  };
  std::visit(Shape{mesh}, collider.shape);
}

void ColliderViews::update(std::span<const Collider> colliders) {
  meshes_.resize(colliders.size());
  views_.clear();
  for (std::size_t i = 0; i < colliders.size(); ++i) {
    Mesh& mesh = meshes_[i];
    const std::array<float, 12> pose = collider_pose(colliders[i].shape);
    if (!mesh.made || pose != mesh.pose) {
      collider_mesh(colliders[i], mesh.positions, mesh.triangles);
      mesh.pose = pose;
      mesh.made = true;
    }
    views_.push_back({colliders[i].name, mesh.positions, mesh.triangles});
  }
}

}  // namespace plume
