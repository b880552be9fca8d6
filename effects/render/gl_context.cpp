#include "effects/render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <GL/osmesa.h>

#include <malloc.h>

#include <mutex>
#include <string>

#include "effects/render/render_error.hpp"

namespace plume {
namespace {

// llvmpipe mallocs the bins of every frame's draws afresh and frees them once the frame
// is drawn. glibc gives the freed top of its heap back to the kernel once it passes
// M_TRIM_THRESHOLD (128 KiB by default), so each frame faulted those pages in again:
// 3,200 page faults (13 MB) a frame on the showcase, 30% of its drawing time.
// Keeping up to kKeptHeap of freed heap lets each frame reuse the pages of the one before.
constexpr int kKeptHeap = 256 << 20;

void keep_freed_heap() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] { mallopt(M_TRIM_THRESHOLD, kKeptHeap); });
#endif
}

}  // namespace

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  keep_freed_heap();
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw RenderError("image size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 1x1 to " + std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide));
  }
  framebuffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) throw RenderError("OSMesa could not create an OpenGL 4.5 core-profile context");
  if (!OSMesaMakeCurrent(context_, framebuffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw RenderError("OSMesa could not make its context current");
  }
  // Top row first, as images are stored.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
}

GlContext::~GlContext() { OSMesaDestroyContext(context_); }

void GlContext::finish() const { glFinish(); }

}  // namespace plume
