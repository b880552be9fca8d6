#pragma once
// What the smoke and fire presets' sprites have over plain round ones: light with
// self-shadowing on lit layers, and procedural textures (sprite_textures.hpp).
//
// Light (final quality only): a lit alpha sprite's colour is multiplied by A + I T, with A
// and I the scene light's ambient and intensity and T its transmittance towards the light
// through every lit sprite (ShadowGrid), applied to the depth-sorted staging colours before
// they are uploaded. Unlit layers keep their colours bit for bit.
// Textures: each sprite gets one more attribute, its texture layer plus one (0: the round
// falloff), uploaded in draw order, alpha sprites sorted and then additive ones; a frame
// with no textured layer uploads nothing and draws with the constant 0.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <plume/light.hpp>
#include <plume/particle_view.hpp>

#include "effects/render/gl_program.hpp"
#include "effects/render/shadow_grid.hpp"

namespace plume {

class SpriteLooks {
 public:
  // The shader location of the texture-layer attribute (shaders.hpp).
  static constexpr unsigned kLayerAttribute = 11;

  SpriteLooks();  // makes and uploads the textures: needs a current context
  ~SpriteLooks();
  SpriteLooks(const SpriteLooks&) = delete;
  SpriteLooks& operator=(const SpriteLooks&) = delete;

  // `keys`: the alpha sprites in draw order, their index in the alpha layers' numbering in
  // the low 32 bits; `rgb`: their colour columns in that order.
  void shade(std::span<const ParticleView> layers, const Light& light, std::span<const std::uint64_t> keys,
             const std::array<float*, 3>& rgb, float default_size);
  void upload(std::span<const ParticleView> layers, std::span<const std::uint64_t> keys, std::size_t additive);
  // With the particle vertex array bound and `sprites` in use: the layer attribute and the
  // texture array.
  void bind(const GlProgram& sprites) const;

 private:
  unsigned texture_ = 0;  // the texture array
  unsigned layers_ = 0;   // buffer of the layer attribute
  bool textured_ = false;  // this frame
  std::vector<float> shade_;  // per alpha sprite in the alpha layers' numbering: A + I T, or 1
  std::vector<float> data_;   // the layer attribute, in draw order
  std::vector<ShadowCasters> casters_;
  ShadowGrid grid_;
};

}  // namespace plume
