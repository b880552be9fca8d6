#pragma once
// The float target a final-quality frame is drawn into, and its way out to the context's
// 8-bit framebuffer: bloom, then the filmic tone map (tone_map.hpp).
//
// The target is RGBA16F with a depth buffer of its own, so additive light (fire, sparks)
// sums past 1 without clipping. Bloom, at a quarter of the size each side:
//   1. bright pass and downsample: each low-resolution pixel is the mean of its 4 x 4
//      full pixels' light above the threshold (c (m - t)+ / m, m the brightest channel);
//   2. a separable Gaussian, binomial weights C(8, k) / 256 (sigma 2 low pixels, 8 full),
//      across then down;
//   3. added back: out = f(exposure (c + strength * bloom)), bloom read bilinearly.
// Light at or below the threshold contributes exactly zero, so bloom brightens only the
// surroundings of bright pixels, within 4 x 4 x 4 = 16 full pixels of them (plus the
// bilinear reads' reach). The low-resolution passes touch 1/16 of the pixels each.
#include <memory>

namespace plume {

struct BloomLook {
  float threshold = 1.0f;  // light above this blooms
  float strength = 0.0f;   // 0: no bloom passes at all
};

class HdrFrame {
 public:
  // Throws RenderError when the float target cannot be made.
  HdrFrame(int width, int height);
  ~HdrFrame();
  HdrFrame(const HdrFrame&) = delete;
  HdrFrame& operator=(const HdrFrame&) = delete;

  // Drawing from here on lands in the float target.
  void bind() const;
  // Bloom and tone map into the context's framebuffer, which is left bound.
  void resolve(float exposure, const BloomLook& bloom);
  // The target's framebuffer and colour texture, for passes over it (motion_blur.hpp).
  [[nodiscard]] unsigned framebuffer() const noexcept { return target_; }
  [[nodiscard]] unsigned colour_texture() const noexcept { return colour_; }

 private:
  struct Passes;
  void bloom_passes(const BloomLook& bloom);
  void release() noexcept;

  int width_;
  int height_;
  int low_width_;
  int low_height_;
  unsigned target_ = 0;      // framebuffer of colour_ and depth_
  unsigned colour_ = 0;      // RGBA16F texture
  unsigned depth_ = 0;       // renderbuffer
  unsigned low_[2] = {0, 0};          // RGBA16F textures at a quarter size
  unsigned low_targets_[2] = {0, 0};  // their framebuffers
  unsigned empty_vao_ = 0;
  std::unique_ptr<Passes> passes_;
};

}  // namespace plume
