#pragma once
// The GLSL (3.30 core) of a final frame's passes over its float target (hdr_frame.hpp):
// each draws one triangle that covers the viewport, made from gl_VertexID, no buffers.
#include <string_view>

namespace plume::shaders {

inline constexpr std::string_view kFullScreenVertex = R"(#version 330 core
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(2.0 * corner - 1.0, 0.0, 1.0);
}
)";

// Bright pass and 4x downsample in one: a low-resolution pixel covers 4 x 4 full pixels,
// read as four bilinear taps of 2 x 2 each. Each tap keeps only the light above the
// threshold, c * max(m - t, 0) / m with m its brightest channel, so nothing at or below
// the threshold ever blooms.
inline constexpr std::string_view kBrightPassFragment = R"(#version 330 core
uniform sampler2D hdr;
uniform vec2 texel;  // 1 / the full size
uniform float threshold;
out vec4 colour;
vec3 above(vec2 at) {
  vec3 c = texture(hdr, at * texel).rgb;
  float m = max(c.r, max(c.g, c.b));
  return c * (max(m - threshold, 0.0) / max(m, 1e-4));
}
void main() {
  vec2 base = 4.0 * floor(gl_FragCoord.xy);
  vec3 sum = above(base + vec2(1.0, 1.0)) + above(base + vec2(3.0, 1.0)) +
             above(base + vec2(1.0, 3.0)) + above(base + vec2(3.0, 3.0));
  colour = vec4(0.25 * sum, 1.0);
}
)";

// One axis of a separable Gaussian: the binomial weights C(8, k) / 256, k = 0..8, a
// Gaussian of sigma 2 low-resolution pixels (8 full pixels), clamped at the edges.
inline constexpr std::string_view kBlurFragment = R"(#version 330 core
uniform sampler2D source;
uniform ivec2 axis;
out vec4 colour;
const float weight[5] = float[](70.0 / 256.0, 56.0 / 256.0, 28.0 / 256.0, 8.0 / 256.0, 1.0 / 256.0);
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(source, 0) - 1;
  vec3 sum = weight[0] * texelFetch(source, p, 0).rgb;
  for (int k = 1; k < 5; ++k) {
    sum += weight[k] * (texelFetch(source, clamp(p + k * axis, ivec2(0), last), 0).rgb +
                        texelFetch(source, clamp(p - k * axis, ivec2(0), last), 0).rgb);
  }
  colour = vec4(sum, 1.0);
}
)";

// The float target, plus the blurred bright light (bilinear from its low resolution),
// times the exposure, through the filmic curve of tone_map.hpp into the 8-bit framebuffer.
inline constexpr std::string_view kToneMapFragment = R"(#version 330 core
uniform sampler2D hdr;
uniform sampler2D bloom;
uniform vec2 bloom_texel;  // 1 / (4 x the bloom size), in full pixels
uniform float bloom_strength;
uniform float exposure;
out vec4 colour;
vec3 filmic(vec3 x) {
  x = max(x, vec3(0.0));
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
void main() {
  vec3 c = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb;
  if (bloom_strength > 0.0) c += bloom_strength * texture(bloom, gl_FragCoord.xy * bloom_texel).rgb;
  colour = vec4(filmic(exposure * c), 1.0);
}
)";

}  // namespace plume::shaders
