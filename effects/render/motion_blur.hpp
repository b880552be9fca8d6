#pragma once
// Motion blur by accumulation: a frame drawn N times, at N instants spread over the
// frame's time (the simulation advanced 1/N of a frame before each), is the mean of the N
// images, out = sum_k c_k / N, a box shutter open for the whole frame. Each sample adds
// c_k / N into an RGBA32F accumulator; the mean then takes the sample's place in the target
// it was drawn into: the float target at final quality, before bloom and the tone map, so
// light is averaged and not its tone-mapped look; the 8-bit framebuffer at draft, copied
// out to a texture first. A moving particle's light spreads over the path it covers in
// the frame, each pixel of that path weighted by the share of the samples that cover it.
//
// Cost: N simulations of 1/N frame (about one frame's steps in all) and N draws, plus one
// full-screen pass per sample and one at the end (two texture reads a pixel each).
#include <optional>

#include "effects/render/gl_program.hpp"

namespace plume {

class MotionBlur {
 public:
  // Throws RenderError when the float accumulator cannot be made.
  MotionBlur(int width, int height);
  ~MotionBlur();
  MotionBlur(const MotionBlur&) = delete;
  MotionBlur& operator=(const MotionBlur&) = delete;

  // Adds weight x the texture (the sample just drawn) into the accumulator; the first
  // sample of a frame replaces what was there.
  void add(unsigned texture, float weight, bool first);
  // The same for the framebuffer bound for reading (the 8-bit one at draft quality).
  void add_framebuffer(float weight, bool first);
  // Writes the mean into `framebuffer` (0: the context's own), which is left bound.
  void write(unsigned framebuffer);

 private:
  int width_;
  int height_;
  unsigned accumulator_ = 0;     // RGBA32F texture
  unsigned target_ = 0;          // its framebuffer
  unsigned copy_ = 0;            // RGBA8 texture: the 8-bit framebuffer's copy, made when needed
  unsigned empty_vao_ = 0;
  GlProgram scaled_;             // weight x a texture
};

}  // namespace plume
