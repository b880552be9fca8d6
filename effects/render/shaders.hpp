#pragma once
// The renderer's GLSL (3.30 core). Particle attributes come straight from a pool's SoA
// columns, one float each, at locations 0-7: px, py, pz, red, green, blue, alpha, size;
// sprites take a streak at 8-10, sx, sy, sz: the path, in metres, covered in the layer's
// stretch time (stretch x velocity), zero where a layer is not stretched; and at 11 the
// sprite's texture layer plus one, 0 for the round falloff (sprite_looks.hpp).
// Every fragment leaves premultiplied colour (rgb * a, a), so one output serves additive
// blending (ONE, ONE) and back-to-front alpha blending (ONE, ONE_MINUS_SRC_ALPHA).
#include <string_view>

namespace plume::shaders {

inline constexpr std::string_view kParticleAttributes = R"(#version 330 core
layout(location = 0) in float px;
layout(location = 1) in float py;
layout(location = 2) in float pz;
layout(location = 3) in float red;
layout(location = 4) in float green;
layout(location = 5) in float blue;
layout(location = 6) in float alpha;
layout(location = 7) in float size;
layout(location = 8) in float sx;
layout(location = 9) in float sy;
layout(location = 10) in float sz;
layout(location = 11) in float sprite;
uniform mat4 view_projection;
)";

// Point sprites: a sprite of world diameter `size` at eye distance w covers
// size * pixels_per_metre / w pixels. Below min_pixels it keeps min_pixels and its alpha
// scales with its diameter over min_pixels, so far particles neither shimmer nor vanish:
// scaled with the area, a spark 40 m off would fade to a tenth, where an eye still sees a
// point of light.
// Depth is taken at the sprite's front, half its size towards the eye, so a flake resting
// on the ground is not cut in half by it.
// A stretched sprite is a capsule on screen: the segment from the particle's position back
// along its streak (p - s to p), projected, thickened by the sprite's radius. The point
// sits at the segment's middle, sized to hold it (at most max_pixels: a longer streak is
// cut to fit), and hands the fragment the segment's half in pixels (x right, y up).
inline constexpr std::string_view kSpriteVertexBody = R"(
uniform vec3 eye;
uniform float pixels_per_metre;
uniform float min_pixels;
uniform float max_pixels;
uniform bool stretched;
uniform vec2 viewport;
flat out vec4 light;
flat out vec4 shape;
flat out vec4 disc;
flat out float sprite_layer;
vec2 window(vec4 clip) { return (0.5 * clip.xy / clip.w + 0.5) * viewport; }
void main() {
  vec3 p = vec3(px, py, pz);
  vec4 clip = view_projection * vec4(p, 1.0);
  float pixels = size * pixels_per_metre / max(clip.w, 1e-6);
  float drawn = clamp(pixels, min_pixels, max_pixels);
  vec2 half_streak = vec2(0.0);
  if (stretched) {
    vec4 tail = view_projection * vec4(p - vec3(sx, sy, sz), 1.0);
    if (clip.w > 1e-6 && tail.w > 1e-6) {
      half_streak = 0.5 * (window(clip) - window(tail));
      float room = 0.5 * (max_pixels - drawn);
      float reach = length(half_streak);
      if (reach > room) half_streak *= room / reach;
      p -= 0.5 * vec3(sx, sy, sz) * (reach > room ? room / reach : 1.0);
      clip = view_projection * vec4(p, 1.0);
    }
  }
  vec3 to_eye = eye - p;
  float eye_distance = max(length(to_eye), 1e-6);
  vec4 front = view_projection * vec4(p + to_eye * min(0.5 * size / eye_distance, 0.5), 1.0);
  gl_Position = vec4(clip.xy, front.z / front.w * clip.w, clip.w);
  float cover = min(1.0, pixels / drawn);
  float point_pixels = drawn + 2.0 * length(half_streak);
  gl_PointSize = point_pixels;
  shape = vec4(half_streak, point_pixels, 4.0 / (drawn * drawn));
  disc = vec4(p, max(clip.w, 1e-6) / pixels_per_metre);
  float a = clamp(alpha, 0.0, 1.0) * cover;
  light = vec4(vec3(red, green, blue) * a, a);
  sprite_layer = sprite;
}
)";

// A soft sprite: with r the distance from the sprite's segment (a point when it is not
// stretched) over its radius, (1 - r^2)^2 is 1 on the segment and falls to 0 with zero
// slope at the rim, so overlapping sprites blend without hard edges. q is the fragment's
// offset from the point's centre in pixels, y up (gl_PointCoord runs down).
// Soft particles: the fragment's world point on the sprite's screen-aligned disc,
// x = centre + (q.x right + q.y up) metres_per_pixel, is at signed height
// h = n . x - n . a over each ground plane (normal n, through a); the light fades as
// clamp(h / radius, 0, 1), radius the sprite's drawn radius in metres, so a sprite that
// meets the ground fades to nothing along the ground line instead of being cut there.
// Sprites drawn under soft_radius (snowflakes, sparks) stay whole: a flake resting on the
// ground is settled snow, not a puff that meets it.
// A textured round sprite takes its texel (sprite_textures.hpp) for the falloff.
// Cost on llvmpipe, which sets up every varying of every point and runs the shader on
// 4 x 4 blocks: a point's values are all flat and packed into three vec4s and a float,
// and the streak, texture and soft fade sit behind branches on the sprite's own values,
// which llvmpipe skips when no pixel of a block takes them; so a plain round flake,
// most of a snowfall, pays for its falloff alone (the showcase's alpha sprites drew in
// 33 ms a frame where six varyings and the streak's arithmetic on every sprite took 42).
inline constexpr std::string_view kSpriteFragment = R"(#version 330 core
flat in vec4 light;
flat in vec4 shape;  // half the streak in pixels (x, y), the point's side, 1 / radius^2 (pixels)
flat in vec4 disc;   // the sprite's centre in the world, metres a pixel there
flat in float sprite_layer;
uniform sampler2DArray sprite_textures;
uniform int soft_planes;
uniform float soft_radius;
uniform vec4 planes[4];  // normal, and normal . point
uniform vec3 right;
uniform vec3 up;
out vec4 colour;
void main() {
  vec2 q = (gl_PointCoord - 0.5) * vec2(1.0, -1.0) * shape.z;
  vec2 half_streak = shape.xy;
  bool streak = half_streak != vec2(0.0);
  vec2 off = q;
  if (streak) off -= clamp(dot(q, half_streak) / dot(half_streak, half_streak), -1.0, 1.0) * half_streak;
  float r2 = dot(off, off) * shape.w;
  if (r2 >= 1.0) discard;
  float falloff = (1.0 - r2) * (1.0 - r2);
  if (sprite_layer > 0.5 && !streak) {
    falloff = texture(sprite_textures, vec3(gl_PointCoord, sprite_layer - 1.0)).r;
  }
  float radius = inversesqrt(shape.w) * disc.w;
  if (soft_planes > 0 && radius >= soft_radius) {
    vec3 world = disc.xyz + (q.x * right + q.y * up) * disc.w;
    for (int i = 0; i < soft_planes; ++i) {
      falloff *= clamp((dot(planes[i].xyz, world) - planes[i].w) / radius, 0.0, 1.0);
    }
  }
  colour = light * falloff;
}
)";

// Springs as lines in their particles' colour.
inline constexpr std::string_view kLineVertexBody = R"(
out vec4 light;
void main() {
  gl_Position = view_projection * vec4(px, py, pz, 1.0);
  float a = 0.8 * clamp(alpha, 0.0, 1.0);
  light = vec4(vec3(red, green, blue) * a, a);
}
)";

inline constexpr std::string_view kLineFragment = R"(#version 330 core
in vec4 light;
out vec4 colour;
void main() { colour = light; }
)";

// A spring mesh's surface, lit by one directional light. The normal is the triangle's own,
// from the screen-space derivatives of the world position, so it follows the mesh every
// frame with nothing to upload; it is turned to face the eye, so both sides of a cloth
// shade alike. Diffuse is Lambert's cos(angle to the light) on the lit side, plus a
// fraction `translucency` of it on the side away from the light (thin cloth lets light
// through); a soft Blinn-Phong highlight, exponent 24, sits on the lit side only.
inline constexpr std::string_view kSurfaceVertexBody = R"(
out vec3 world;
out vec3 tint;
void main() {
  world = vec3(px, py, pz);
  gl_Position = view_projection * vec4(world, 1.0);
  tint = vec3(red, green, blue);
}
)";

inline constexpr std::string_view kSurfaceFragment = R"(#version 330 core
in vec3 world;
in vec3 tint;
uniform vec3 eye;
uniform vec3 light_direction;
uniform float ambient;
uniform float translucency;
uniform float specular;
out vec4 colour;
void main() {
  vec3 n = normalize(cross(dFdx(world), dFdy(world)));
  vec3 v = normalize(eye - world);
  if (dot(n, v) < 0.0) n = -n;
  float facing = dot(n, light_direction);
  float diffuse = max(facing, 0.0) + translucency * max(-facing, 0.0);
  vec3 h = normalize(light_direction + v);
  float highlight = facing > 0.0 ? specular * pow(max(dot(n, h), 0.0), 24.0) : 0.0;
  colour = vec4(tint * (ambient + (1.0 - ambient) * diffuse) + vec3(highlight), 1.0);
}
)";

// A ground plane: a faint sheet with a one-metre grid, fading out towards the edge of its
// patch. Grid lines thinner than a pixel fade away rather than alias into moire.
inline constexpr std::string_view kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 plane_uv;
uniform mat4 view_projection;
out vec2 uv;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  uv = plane_uv;
}
)";

inline constexpr std::string_view kGroundFragment = R"(#version 330 core
in vec2 uv;
uniform float extent;
uniform vec3 tint;
out vec4 colour;
void main() {
  vec2 width = max(fwidth(uv), vec2(1e-6));
  vec2 to_line = 0.5 - abs(fract(uv) - 0.5);
  vec2 on_line = 1.0 - clamp(to_line / width, 0.0, 1.0);
  float line = max(on_line.x, on_line.y) * (1.0 - smoothstep(0.15, 0.5, max(width.x, width.y)));
  float fade = 1.0 - smoothstep(0.35 * extent, extent, length(uv));
  float a = fade * (0.12 + 0.3 * line);
  colour = vec4(tint * a, a);
}
)";

}  // namespace plume::shaders
