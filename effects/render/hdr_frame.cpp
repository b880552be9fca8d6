#include "effects/render/hdr_frame.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include "effects/render/gl_program.hpp"
#include "effects/render/gl_target.hpp"
#include "effects/render/post_shaders.hpp"
#include <string>

#include "effects/render/render_error.hpp"

namespace plume {
namespace {

// The bloom chain's scale: a low-resolution pixel covers kDownsample^2 full pixels.
constexpr int kDownsample = 4;

void require_complete(const char* what) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("OSMesa cannot draw into a float ") + what);
  }
}

}  // namespace

struct HdrFrame::Passes {
  GlProgram bright{"bloom bright pass", shaders::kFullScreenVertex, shaders::kBrightPassFragment};
  GlProgram blur{"bloom blur", shaders::kFullScreenVertex, shaders::kBlurFragment};
  GlProgram tone_map{"tone map", shaders::kFullScreenVertex, shaders::kToneMapFragment};
};

HdrFrame::HdrFrame(int width, int height)
    : width_(width),
      height_(height),
      low_width_((width + kDownsample - 1) / kDownsample),
      low_height_((height + kDownsample - 1) / kDownsample) {
  // Linear filtering serves the bright pass, whose bilinear taps each average 2 x 2; the
  // tone map reads texel for texel (texelFetch ignores the filter).
  colour_ = new_colour_texture(width, height, GL_RGBA16F, GL_HALF_FLOAT, GL_LINEAR);
  target_ = new_colour_target(colour_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  try {
    require_complete("target");
    for (int i = 0; i < 2; ++i) {
      low_[i] = new_colour_texture(low_width_, low_height_, GL_RGBA16F, GL_HALF_FLOAT, GL_LINEAR);
      low_targets_[i] = new_colour_target(low_[i]);
      require_complete("bloom target");
    }
    passes_ = std::make_unique<Passes>();
  } catch (...) {
    release();
    throw;
  }
  glGenVertexArrays(1, &empty_vao_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

HdrFrame::~HdrFrame() { release(); }

void HdrFrame::release() noexcept {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteFramebuffers(2, low_targets_);
  glDeleteTextures(2, low_);
  glDeleteFramebuffers(1, &target_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteTextures(1, &colour_);
}

void HdrFrame::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, target_);
  glViewport(0, 0, width_, height_);
}

void HdrFrame::bloom_passes(const BloomLook& bloom) {
  glViewport(0, 0, low_width_, low_height_);
  // Bright pass: the full target into low_[0].
  glBindFramebuffer(GL_FRAMEBUFFER, low_targets_[0]);
  passes_->bright.use();
  glUniform1i(passes_->bright.uniform("hdr"), 0);
  glUniform2f(passes_->bright.uniform("texel"), 1.0f / static_cast<float>(width_), 1.0f / static_cast<float>(height_));
  glUniform1f(passes_->bright.uniform("threshold"), bloom.threshold);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  // Across into low_[1], then down back into low_[0].
  passes_->blur.use();
  glUniform1i(passes_->blur.uniform("source"), 0);
  for (int pass = 0; pass < 2; ++pass) {
    glBindFramebuffer(GL_FRAMEBUFFER, low_targets_[1 - pass]);
    glUniform2i(passes_->blur.uniform("axis"), pass == 0 ? 1 : 0, pass == 0 ? 0 : 1);
    glBindTexture(GL_TEXTURE_2D, low_[pass]);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
}

void HdrFrame::resolve(float exposure, const BloomLook& bloom) {
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vao_);
  glActiveTexture(GL_TEXTURE0);
  if (bloom.strength > 0.0f) bloom_passes(bloom);

  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width_, height_);
  passes_->tone_map.use();
  glUniform1i(passes_->tone_map.uniform("hdr"), 0);
  glUniform1i(passes_->tone_map.uniform("bloom"), 1);
  glUniform2f(passes_->tone_map.uniform("bloom_texel"), 1.0f / static_cast<float>(kDownsample * low_width_),
              1.0f / static_cast<float>(kDownsample * low_height_));
  glUniform1f(passes_->tone_map.uniform("bloom_strength"), bloom.strength);
  glUniform1f(passes_->tone_map.uniform("exposure"), exposure);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, low_[0]);
  glActiveTexture(GL_TEXTURE0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_BLEND);
}

}  // namespace plume
