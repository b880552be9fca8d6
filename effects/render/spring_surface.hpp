#pragma once
// The surface of a spring mesh, as triangles found in its springs: three particles joined
// pairwise by springs whose longest side, where the mesh starts, is at most
// kSurfaceSideRatio times its shortest spring. A cloth's cell (sides s, s and a shear
// diagonal s sqrt 2) gives its triangles; a bend spring (2 s) closes none, so folds across
// two cells are not drawn. A jello's lattice gives its faces and inner planes, which the
// depth test hides. Triangles come sorted by their corners' indices, so the same springs
// give the same list.
#include <cstdint>
#include <span>
#include <vector>

namespace plume {

// Just over sqrt 2: a square cell's diagonal, with room for a mesh that starts stretched.
inline constexpr float kSurfaceSideRatio = 1.5f;

// Index triples into the particles x, y, z (count of them); springs are pairs of indices,
// as ParticleView::springs. Springs naming a particle past `count` are ignored.
std::vector<std::uint32_t> surface_triangles(std::span<const std::uint32_t> springs, std::span<const float> x,
                                             std::span<const float> y, std::span<const float> z);

}  // namespace plume
