#pragma once
// An off-screen OpenGL 4.5 core-profile context (OSMesa on llvmpipe: no display, no GPU)
// drawing into a width x height RGBA framebuffer in host memory, with a depth buffer.
// Rows are stored top to bottom, so after finish() the pixels are an image as they stand.
#include <cstdint>
#include <vector>

struct osmesa_context;

namespace plume {

// Sizes the renderer accepts: llvmpipe's framebuffer limit on each side.
inline constexpr int kMaxImageSide = 8192;

class GlContext {
 public:
  // Creates the context and makes it current on the calling thread. Throws RenderError when
  // the size is outside [1, kMaxImageSide] or OSMesa cannot give a 4.5 core context.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  // Waits for the drawing to land in the framebuffer.
  void finish() const;
  // RGBA, 4 bytes a pixel, top row first; valid after finish().
  [[nodiscard]] const std::uint8_t* pixels() const noexcept { return framebuffer_.data(); }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> framebuffer_;
  osmesa_context* context_ = nullptr;
};

}  // namespace plume
