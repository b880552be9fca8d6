#include "effects/render/sprite_looks.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <algorithm>

#include "core/parallel.hpp"
#include "effects/render/sprite_textures.hpp"
#include "effects/scene/float3_conversion.hpp"

namespace plume {
namespace {

// Sprites per task in the shading and layer loops: as the renderer's gather, enough work
// to outweigh a task's scheduling on 100,000 sprites.
constexpr std::size_t kGrain = 16384;

// The texture unit the sprites sample: away from unit 0, which the float target's passes use.
constexpr GLint kTextureUnit = 3;

// Where each alpha layer's sprites start in the alpha layers' numbering (the depth keys'
// low 32 bits), and the layer.
struct AlphaLayer {
  std::size_t start;
  const ParticleView* layer;
};

std::vector<AlphaLayer> alpha_layers(std::span<const ParticleView> layers) {
  std::vector<AlphaLayer> out;
  std::size_t start = 0;
  for (const ParticleView& layer : layers) {
    if (layer.blend != BlendMode::alpha) continue;
    out.push_back({start, &layer});
    start += layer.count;
  }
  return out;
}

// The alpha layer holding sprite j, and j's index in it.
std::pair<const ParticleView*, std::size_t> locate(std::span<const AlphaLayer> alpha, std::size_t j) {
  std::size_t s = alpha.size() - 1;
  while (alpha[s].start > j) --s;
  return {alpha[s].layer, j - alpha[s].start};
}

float texture_layer(const ParticleView& layer, std::size_t i) {
  const std::uint64_t id = layer.id.empty() ? i : layer.id[i];
  const float age = layer.age.empty() ? 0.0f : layer.age[i];
  return sprite_layer(layer.sprite, id, age);
}

const float* column(std::span<const float> c) { return c.empty() ? nullptr : c.data(); }

}  // namespace

SpriteLooks::SpriteLooks() {
  const SpriteTextures textures = make_sprite_textures();
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, textures.side, textures.side, textures.layers, 0, GL_RED,
               GL_UNSIGNED_BYTE, textures.texels.data());
  // Bilinear, no mipmaps: sprites are seldom smaller than the 64-texel side, and a puff's
  // noise is soft enough not to shimmer where they are.
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  glGenBuffers(1, &layers_);
}

SpriteLooks::~SpriteLooks() {
  glDeleteBuffers(1, &layers_);
  glDeleteTextures(1, &texture_);
}

void SpriteLooks::shade(std::span<const ParticleView> layers, const Light& light, std::span<const std::uint64_t> keys,
                        const std::array<float*, 3>& rgb, float default_size) {
  const std::vector<AlphaLayer> alpha = alpha_layers(layers);
  bool lit = false;
  for (const AlphaLayer& a : alpha) lit = lit || (a.layer->lit && a.layer->count > 0);
  if (!lit) return;

  shade_.assign(keys.size(), 1.0f);
  casters_.clear();
  for (const AlphaLayer& a : alpha) {
    const ParticleView& l = *a.layer;
    if (!l.lit) continue;
    casters_.push_back(ShadowCasters{l.count, l.x.data(), l.y.data(), l.z.data(), column(l.size), column(l.alpha),
                                     default_size, shade_.data() + a.start});
  }
  grid_.transmittance(casters_, to_vec3f(light.direction), light.shadow_opacity);
  // T to A + I T, over the lit layers only: the unlit keep exactly 1.
  for (const ShadowCasters& c : casters_) {
    const float ambient = light.ambient, intensity = light.intensity;
    std::transform(c.transmittance, c.transmittance + c.count, c.transmittance,
                   [=](float t) { return ambient + intensity * t; });
  }

  const float* shade = shade_.data();
  const std::uint64_t* order = keys.data();
  const std::array<float*, 3> out = rgb;
  parallel_blocks(keys.size(), kGrain, [=](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k != end; ++k) {
      const float s = shade[order[k] & 0xffffffffu];
      for (float* channel : out) channel[k] *= s;
    }
  });
}

void SpriteLooks::upload(std::span<const ParticleView> layers, std::span<const std::uint64_t> keys,
                         std::size_t additive) {
  textured_ = std::any_of(layers.begin(), layers.end(),
                          [](const ParticleView& l) { return l.sprite != SpriteShape::round && l.count > 0; });
  if (!textured_) return;
  data_.resize(keys.size() + additive);
  if (!keys.empty()) {
    const std::vector<AlphaLayer> alpha = alpha_layers(layers);
    const AlphaLayer* list = alpha.data();
    const std::size_t count = alpha.size();
    const std::uint64_t* order = keys.data();
    float* out = data_.data();
    parallel_blocks(keys.size(), kGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k) {
        const auto [layer, i] = locate({list, count}, static_cast<std::size_t>(order[k] & 0xffffffffu));
        out[k] = texture_layer(*layer, i);
      }
    });
  }
  std::size_t offset = keys.size();
  for (const ParticleView& layer : layers) {
    if (layer.blend != BlendMode::additive) continue;
    float* out = data_.data() + offset;
    const ParticleView* source = &layer;
    parallel_blocks(layer.count, kGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) out[i] = texture_layer(*source, i);
    });
    offset += layer.count;
  }
  glBindBuffer(GL_ARRAY_BUFFER, layers_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data_.size() * sizeof(float)), data_.data(), GL_STREAM_DRAW);
}

void SpriteLooks::bind(const GlProgram& sprites) const {
  if (textured_) {
    glBindBuffer(GL_ARRAY_BUFFER, layers_);
    glVertexAttribPointer(kLayerAttribute, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(kLayerAttribute);
  } else {
    glDisableVertexAttribArray(kLayerAttribute);
    glVertexAttrib1f(kLayerAttribute, 0.0f);
  }
  glActiveTexture(GL_TEXTURE0 + kTextureUnit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(sprites.uniform("sprite_textures"), kTextureUnit);
}

}  // namespace plume
