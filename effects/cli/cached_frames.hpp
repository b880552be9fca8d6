#pragma once
// CachedFrames: `plume render --from-cache DIR` draws frames from a `plume simulate
// --cache DIR --cache-format ply` run instead of simulating them. Per-particle state comes
// from the files (position, velocity, colour, alpha, size, age, id, and each particle's
// place in its pool); what the scene decides comes from a World built from the scene and
// never stepped: the effects and their layers in the World's order, each layer's blend
// mode, streak length, sprite texture, whether the light shades it, trail, and columns (a layer
// without colour or size columns is drawn in the renderer's defaults, whatever the file
// holds for them), the springs of cloth and jello, the camera and the ground. The views handed out are those the World would have handed
// out at that step, so each frame draws to the same bytes.
//
// Every file is checked against the run: its fingerprint (scene, dt, integrator, seed),
// its step, the effect and layers the scene has, each layer's pool order a permutation and
// the springs inside it; anything else is refused with a CacheError naming the file.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <plume/world.hpp>

#include "core/particle_pool.hpp"
#include "effects/cache/cache_frame.hpp"
#include "effects/presets/layer_blueprint.hpp"
#include "effects/world/collider_mesh.hpp"

namespace plume::cli {

class CachedFrames {
 public:
  // `world` is built from the scene, unstepped, and outlives this; `fingerprint` is the
  // run's (run_fingerprint). Reads the folder's first frame to learn the cache's spacing;
  // throws CacheError when it is missing or not this run's.
  CachedFrames(const World& world, std::filesystem::path folder, std::uint64_t fingerprint);

  // The steps between the cache's frames.
  [[nodiscard]] std::uint64_t steps_apart() const noexcept { return steps_apart_; }
  // The file holding `effect` at the cached frame `frame`.
  [[nodiscard]] std::filesystem::path file(const std::string& effect, std::uint64_t frame) const;

  // How many frames back the longest trail of any layer reaches (0: no trails).
  [[nodiscard]] std::uint64_t longest_trail() const noexcept;

  // The layers as the World showed them after `step` steps (a multiple of steps_apart()),
  // valid until the next call. Throws CacheError.
  std::span<const ParticleView> at_step(std::uint64_t step);
  // The scene's colliders as the World showed them after `step` steps: each kinematic one
  // moved that many steps, as the World moves its own copy; valid until the next call.
  std::span<const ColliderView> colliders_at_step(std::uint64_t step);

 private:
  // What the scene says of one layer of one effect: its blueprint (in the World's
  // effect), blend mode and springs.
  struct LayerStyle {
    const LayerBlueprint* blueprint = nullptr;
    BlendMode blend = BlendMode::alpha;
    std::vector<std::uint32_t> springs;
  };
  struct EffectStyle {
    std::string name;
    std::vector<LayerStyle> layers;
  };
  // A layer read back, its rows in pool order: a column per attribute the cache holds.
  struct LayerColumns {
    std::array<std::vector<float>, kAttributeCount> of;
    std::vector<std::uint64_t> id;
  };

  std::filesystem::path folder_;
  std::uint64_t fingerprint_;
  std::vector<Collider> scene_colliders_;  // as the unstepped World has them
  std::vector<Collider> colliders_;        // moved colliders_step_ steps
  std::uint64_t colliders_step_ = 0;
  float step_seconds_ = 0.0f;
  ColliderViews collider_views_;
  std::uint64_t steps_apart_ = 1;
  std::vector<EffectStyle> effects_;
  CacheFrame frame_;
  std::vector<LayerColumns> columns_;  // one per layer drawn, reused frame to frame
  std::vector<std::uint8_t> placed_;   // the pool slots a layer's rows have filled so far
  std::vector<ParticleView> views_;
};

}  // namespace plume::cli
