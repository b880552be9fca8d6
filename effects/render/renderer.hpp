#pragma once
// The off-screen particle renderer: point sprites on an OSMesa core-profile context.
//
// A frame (into the float target at final quality, hdr_frame.hpp): clear to the
// background; draw the ground planes faintly, with depth; draw each spring mesh's surface as lit, opaque triangles (spring_surface.hpp), with depth, and the
// springs as lines where asked for or where they close no triangle; draw the alpha-blended
// sprites of every alpha layer but the surfaces' together, sorted back to front
// (premultiplied: ONE, ONE_MINUS_SRC_ALPHA); then the additive sprites (ONE, ONE), whose
// order does not matter; at final quality, bloom and the tone map bring the float target
// into the 8-bit framebuffer. Sprites test depth but do not write it, so the
// ground and cloth hide what is behind them while sprites never hide one another; big
// sprites fade where they meet a ground plane (soft particles, shaders.hpp). Trailed
// layers' ribbons (trail_ribbons.hpp) go just before the sprites; a frame drawn as several
// samples is their mean (motion_blur.hpp).
//
// Pools upload column by column into GL buffers, one per attribute; the three streak
// columns (stretch x velocity, for sprites drawn along their motion) only where a layer
// of that kind is stretched, else those attributes are constant zero. Additive layers
// go straight from their pools' columns. Alpha sprites of every alpha layer are depth
// sorted together, in parallel (oneTBB, in the caller's task arena: DepthSort), over 64-bit
// keys, depth above and index below, so the order, and the frame, is the same at any
// thread count; they are then gathered in that order into staging columns, so
// that both kinds draw with one unindexed call each (llvmpipe fetches indexed points far
// more slowly). Springs are gathered into a small line buffer of their own. Buffers and
// scratch grow to the largest frame seen and are then reused.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "effects/render/depth_sort.hpp"
#include "effects/render/gl_context.hpp"
#include "effects/render/gl_program.hpp"
#include "effects/render/hdr_frame.hpp"
#include "effects/render/image.hpp"
#include "effects/render/motion_blur.hpp"
#include "effects/render/render_quality.hpp"
#include "effects/render/render_scene.hpp"
#include "effects/render/sprite_looks.hpp"
#include "effects/render/trail_history.hpp"
#include "effects/render/trail_ribbons.hpp"
#include "effects/render/view_transform.hpp"

namespace plume {

struct RenderStyle {
  std::array<float, 3> background{0.02f, 0.025f, 0.045f};
  std::array<float, 3> ground_tint{0.55f, 0.6f, 0.7f};
  // The colliders' surfaces: a grey stone, lit as the spring meshes are.
  std::array<float, 3> collider_tint{0.46f, 0.44f, 0.42f};
  // The look of particles whose pool has no colour or size columns (a "particles" effect).
  std::array<float, 4> default_colour{0.75f, 0.85f, 1.0f, 1.0f};
  float default_size = 0.08f;  // metres
  float min_pixels = 1.5f;     // the smallest sprite drawn, in pixels
  // The light on spring meshes: its direction (towards the light, normalised when drawn),
  // the share of light everywhere, the share let through a thin surface, the highlight.
  std::array<float, 3> light_direction{-0.35f, 0.8f, 0.5f};
  float ambient = 0.22f;
  float translucency = 0.35f;
  float specular = 0.25f;
  bool spring_lines = false;  // springs as lines over the surfaces too
  // Sprites of at least soft_radius (m, as drawn) fade where they meet a ground plane
  // (the first four), over their radius.
  bool soft_particles = true;
  float soft_radius = 0.1f;
  RenderQuality quality = RenderQuality::final;
  float exposure = 1.0f;  // final only: the tone map sees exposure * light
  BloomLook bloom{.threshold = 1.0f, .strength = 0.8f};
};

class Renderer {
 public:
  // Throws RenderError when the context or the shaders cannot be made.
  Renderer(int width, int height, RenderStyle style = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene and reads it back; the image stays valid until the next render().
  // Each drawn or observed frame also takes its trailed layers' positions as their trails'
  // newest points.
  const Image& render(const RenderScene& scene);
  // Sample `sample` of `samples` of a motion-blurred frame (samples > 1), drawn at its own
  // instant in the frame; after the last, the frame is their mean, read back and returned.
  // Returns null before the last.
  const Image* render_sample(const RenderScene& scene, int sample, int samples);
  // A frame simulated but not drawn (before a --frame-range): only its trails' points, so
  // the frames drawn after it have the trails of a render that drew it.
  void observe(const RenderScene& scene);

  [[nodiscard]] int width() const noexcept { return context_.width(); }
  [[nodiscard]] int height() const noexcept { return context_.height(); }

 private:
  // Position, colour, size, and the streak (stretch x velocity) of stretched layers.
  static constexpr std::size_t kAttributes = 11;
  static constexpr std::size_t kRoundAttributes = 8;  // all but the streak
  struct Source;

  void sort_alpha(const RenderScene& scene, const ViewTransform& view);
  void upload(const RenderScene& scene);
  void find_surfaces(const RenderScene& scene);
  void draw_grounds(const RenderScene& scene, const ViewTransform& view);
  bool draw_surfaces(const RenderScene& scene, const ViewTransform& view);
  bool draw_springs(const RenderScene& scene, const ViewTransform& view);
  void draw_sprites(const RenderScene& scene, const ViewTransform& view, bool depth_written);
  void draw_trails(const RenderScene& scene, const ViewTransform& view, bool depth_written);
  void read_back();

  GlContext context_;
  RenderStyle style_;
  std::optional<HdrFrame> hdr_;  // final quality only
  GlProgram sprites_;
  GlProgram lines_;
  GlProgram ground_;
  GlProgram surfaces_;
  SpriteLooks looks_;  // lit smoke, sprite textures
  float max_point_pixels_ = 1.0f;
  unsigned particle_vao_ = 0;
  std::array<unsigned, kAttributes> columns_{};
  unsigned line_vao_ = 0;
  unsigned line_vertices_ = 0;
  unsigned ground_vao_ = 0;
  unsigned ground_vertices_ = 0;
  std::size_t capacity_ = 0;  // particles each column buffer holds
  std::size_t sorted_ = 0;    // alpha sprites this frame, first in the buffers
  std::size_t additive_ = 0;  // additive sprites this frame, after them
  bool sorted_stretched_ = false;    // whether any alpha layer this frame is stretched
  bool additive_stretched_ = false;  // and any additive one
  std::vector<float> fill_;   // a column a pool lacks, filled with its default; or a streak, stretch x v
  std::vector<std::uint64_t> keys_;  // depth sort: back-to-front depth, then index
  DepthSort depth_sort_;
  std::array<std::vector<float>, kAttributes> staging_;  // alpha sprites, sorted
  std::vector<float> line_data_;  // two vertices a spring: x, y, z, r, g, b, a
  std::vector<Source> sources_;   // the alpha layers the sorted sprites are gathered from
  // A spring mesh's triangles, found once from its springs (which never change) and its
  // particles where it was first drawn.
  struct Surface {
    const std::uint32_t* springs;
    std::size_t spring_ends;
    std::size_t particles;
    std::vector<std::uint32_t> triangles;
  };
  std::vector<Surface> surfaces_found_;
  std::vector<const Surface*> layer_surfaces_;  // this frame, per layer: null if drawn as sprites
  std::vector<ParticleView> sprite_layers_;     // this frame's layers without a surface
  TrailHistory trail_history_;
  std::unique_ptr<TrailRibbons> trail_ribbons_;  // made for the first trailed layer
  std::unique_ptr<MotionBlur> motion_blur_;      // made for the first blurred frame
  Image image_;
};

}  // namespace plume
