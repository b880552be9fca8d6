#pragma once
// Trails drawn as ribbons: each trailed particle's live position followed by its samples
// from earlier frames (trail_history.hpp), newest first, as one camera-facing triangle
// strip. Point k of a trail of L points sits at t = k / (L - 1) along it, so a young trail
// is as wide and bright near its head as an old one: half width w (1 - t) / 2 and alpha
// a (1 - t)^fade, a the particle's alpha now, the colour its colour now. At point p the
// ribbon spans p +- h n, n = normalise(tangent x (eye - p)), the tangent from the
// neighbouring points, so the ribbon lies across the line of sight. A ribbon under
// min_pixels wide keeps min_pixels and its alpha scales by how much it was widened, as
// sprites do, so far trails thin out instead of breaking into dashes.
//
// All ribbons go into one strip, joined by repeated vertices (zero-area triangles), at a
// fixed stride of 2 L + 2 vertices a particle, so the vertices are written in parallel
// blocks with no prefix sum and the same at any thread count. Additive layers' ribbons add
// up (ONE, ONE); alpha layers' are blended unsorted (ONE, ONE_MINUS_SRC_ALPHA), before the
// sprites, which are drawn over them.
#include <array>
#include <span>
#include <vector>

#include <plume/particle_view.hpp>

#include "effects/render/gl_program.hpp"
#include "effects/render/trail_history.hpp"
#include "effects/render/view_transform.hpp"

namespace plume {

class TrailRibbons {
 public:
  TrailRibbons();
  ~TrailRibbons();
  TrailRibbons(const TrailRibbons&) = delete;
  TrailRibbons& operator=(const TrailRibbons&) = delete;

  // Draws the ribbons of the layers `history` matched last. `fallback_colour` stands in
  // where a layer has no colour columns.
  void draw(std::span<const ParticleView> layers, const TrailHistory& history, const ViewTransform& view,
            const std::array<float, 4>& fallback_colour, float min_pixels);

 private:
  std::size_t build(const ParticleView& layer, const TrailHistory::Layer& history, const ViewTransform& view,
                    const std::array<float, 4>& fallback_colour, float min_pixels, std::size_t first);

  GlProgram program_;
  unsigned vao_ = 0;
  unsigned buffer_ = 0;
  std::size_t capacity_ = 0;     // vertices the buffer holds
  std::vector<float> vertices_;  // kFloats per vertex
};

}  // namespace plume
