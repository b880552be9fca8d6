#include "effects/render/motion_blur.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <string_view>

#include "effects/render/gl_target.hpp"
#include "effects/render/post_shaders.hpp"
#include "effects/render/render_error.hpp"

namespace plume {
namespace {

constexpr std::string_view kScaledFragment = R"(#version 330 core
uniform sampler2D source;
uniform float weight;
out vec4 colour;
void main() { colour = weight * texelFetch(source, ivec2(gl_FragCoord.xy), 0); }
)";

}  // namespace

MotionBlur::MotionBlur(int width, int height)
    : width_(width), height_(height), scaled_("motion blur", shaders::kFullScreenVertex, kScaledFragment) {
  GLint drawn = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
  // Nearest filtering: every pass reads texel for texel.
  accumulator_ = new_colour_texture(width, height, GL_RGBA32F, GL_FLOAT, GL_NEAREST);
  target_ = new_colour_target(accumulator_);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(drawn));
  if (!complete) {
    glDeleteFramebuffers(1, &target_);
    glDeleteTextures(1, &accumulator_);
    throw RenderError("OSMesa cannot draw into a float motion-blur accumulator");
  }
  glGenVertexArrays(1, &empty_vao_);
}

MotionBlur::~MotionBlur() {
  glDeleteVertexArrays(1, &empty_vao_);
  glDeleteFramebuffers(1, &target_);
  glDeleteTextures(1, &accumulator_);
  if (copy_ != 0) glDeleteTextures(1, &copy_);
}

void MotionBlur::add(unsigned texture, float weight, bool first) {
  glBindFramebuffer(GL_FRAMEBUFFER, target_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  if (first) {
    glDisable(GL_BLEND);
  } else {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
  }
  glBindVertexArray(empty_vao_);
  scaled_.use();
  glUniform1i(scaled_.uniform("source"), 0);
  glUniform1f(scaled_.uniform("weight"), weight);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_BLEND);
}

void MotionBlur::add_framebuffer(float weight, bool first) {
  if (copy_ == 0) copy_ = new_colour_texture(width_, height_, GL_RGBA8, GL_UNSIGNED_BYTE, GL_NEAREST);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, copy_);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, width_, height_);
  add(copy_, weight, first);
}

void MotionBlur::write(unsigned framebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vao_);
  scaled_.use();
  glUniform1i(scaled_.uniform("source"), 0);
  glUniform1f(scaled_.uniform("weight"), 1.0f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, accumulator_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnable(GL_BLEND);
}

}  // namespace plume
