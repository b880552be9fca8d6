#pragma once
// Off-screen colour targets for the post passes (bloom, tone map, motion blur): a 2D
// texture of a given storage and the framebuffer that draws into it. Both need a current
// context (GlContext); the caller owns and deletes what they return.

namespace plume {

// An empty width x height RGBA texture stored as `internal_format` (GL_RGBA16F,
// GL_RGBA32F, GL_RGBA8) from `type` texels, filtered by `filter` and clamped at its edges,
// left bound to GL_TEXTURE_2D.
unsigned new_colour_texture(int width, int height, int internal_format, unsigned type, int filter);

// A framebuffer whose colour attachment is `texture`, left bound to GL_FRAMEBUFFER.
unsigned new_colour_target(unsigned texture);

}  // namespace plume
