#include "effects/render/motion_blur.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <string_view>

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

GLuint texture_of(int width, int height, GLint format, GLenum type) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, GL_RGBA, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return texture;
}

}  // namespace

MotionBlur::MotionBlur(int width, int height)
    : width_(width), height_(height), scaled_("motion blur", shaders::kFullScreenVertex, kScaledFragment) {
  GLint drawn = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawn);
  accumulator_ = texture_of(width, height, GL_RGBA32F, GL_FLOAT);
  glGenFramebuffers(1, &target_);
  glBindFramebuffer(GL_FRAMEBUFFER, target_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, accumulator_, 0);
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
  if (copy_ == 0) copy_ = texture_of(width_, height_, GL_RGBA8, GL_UNSIGNED_BYTE);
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
