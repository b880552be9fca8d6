#pragma once
// A signed distance field: a level set's samples on a dense lattice (loaded once from an
// OpenVDB file at scene load, effects/scene/level_set_file.hpp), placed in the world by a
// centre and a rotation. The solid is phi < 0.
//   distance: phi trilinear in the lattice's voxels (so continuous), at p's place in the
//             lattice's frame q = R^T (p - centre) + middle;
//   normal:   R grad phi / |grad phi|, grad phi by central differences of the trilinear field
//             half a voxel either side (smoother than the patch's own gradient, which jumps
//             between voxels);
//   entry:    conservative advancement along the segment, clipped to the lattice's box: at
//             t, phi(t) > 0 is a distance the field cannot fall to zero within, so t moves on
//             by phi / |d|_1, d the segment (each partial derivative of a trilinear patch is
//             an average of its samples' differences, at most 1 for samples of a distance, so
//             |d phi / d t| <= |d|_1), and by a quarter voxel at least; the first sample with
//             phi <= 0 is bisected against the last outside. A step that would pass the
//             segment's end ends there, so nothing tunnels at any speed; only a dip into the
//             solid shorter than the quarter voxel (a graze, ending outside) goes unseen.
// The lattice's box holds the whole solid (a closed surface and its band: the loader pads
// it with the band's outside value). Outside the box the distance is the distance to the box plus phi at the
// box's nearest point, and the normal that point's.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/colliders/aabb.hpp"
#include "core/colliders/surface_distance.hpp"

namespace plume {

// phi at voxel centres: samples[(k * ny + j) * nx + i] at lower + voxel (i, j, k), in metres.
struct LevelSetLattice {
  Vec3f lower{0.0f, 0.0f, 0.0f};  // where sample (0, 0, 0) is, in the file's world frame
  float voxel = 1.0f;             // metres, > 0
  std::array<std::size_t, 3> counts{2, 2, 2};  // samples along x, y, z, each >= 2
  std::vector<float> samples;

  [[nodiscard]] Vec3f upper() const noexcept {
    return lower + voxel * Vec3f(static_cast<float>(counts[0] - 1), static_cast<float>(counts[1] - 1),
                                 static_cast<float>(counts[2] - 1));
  }
  [[nodiscard]] Vec3f middle() const noexcept { return 0.5f * (lower + upper()); }
};

struct LevelSet {
  // Shared by the copies every effect's model makes.
  std::shared_ptr<const LevelSetLattice> lattice;
  Vec3f centre{0.0f, 0.0f, 0.0f};  // where the lattice's middle is
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();

  // As loaded: the file's world frame.
  [[nodiscard]] static LevelSet at_rest(std::shared_ptr<const LevelSetLattice> lattice);
};

[[nodiscard]] SurfaceDistance surface_distance(const LevelSet& level_set, const Vec3f& p) noexcept;
[[nodiscard]] float segment_entry(const LevelSet& level_set, const Vec3f& p0, const Vec3f& s) noexcept;
// Where the segment first leaves the shape into phi > 0 (a container's solid), or kNoHit.
[[nodiscard]] float segment_exit(const LevelSet& level_set, const Vec3f& p0, const Vec3f& s) noexcept;
[[nodiscard]] Aabb bounds(const LevelSet& level_set) noexcept;

}  // namespace plume
