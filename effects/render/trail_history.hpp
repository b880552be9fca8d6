#pragma once
// The last positions of every trailed particle, one sampled per frame, kept on the
// renderer's side: the simulation neither stores nor checkpoints them, and a render that
// skips frames (--frame-range) still samples the frames it does not draw, so a frame's
// trails are the same however the render reached it.
//
// A layer's history is a ring of `length - 1` samples per particle, SoA: columns x, y, z
// of rows x ring slots, one row per live particle, rows in ascending particle id (ids are
// unique in a layer and never reused; slots move under compaction, ids do not). Each
// frame the live particles are sorted by id and merged with the rows of the frame before,
// so a particle finds its row in O(1) after an O(n log n) sort; the rows are carried into
// a second set of columns in the new order (swapped in afterwards), the new sample goes
// into the ring slot of this frame, and every row counts how many slots hold its samples.
// Columns grow to the largest frame seen and are then reused: nothing allocates once warm.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <plume/effect_handle.hpp>
#include <plume/particle_view.hpp>

namespace plume {

class TrailHistory {
 public:
  // One layer's rows, matched to the frame being drawn.
  struct Layer {
    EffectHandle effect;
    std::string name;
    std::uint32_t ring = 0;     // samples a row holds: the trail's length - 1
    std::uint64_t frames = 0;   // samples taken so far; the newest is in slot (frames - 1) % ring
    std::size_t rows = 0;
    std::vector<std::uint64_t> ids;               // per row, ascending
    std::vector<std::uint32_t> counts;            // per row: slots holding its samples
    std::vector<float> x, y, z;                   // row * ring + slot
    // This frame's particles in ascending id: each one's slot in the view and its row in
    // the history above (rows when it is new).
    std::vector<std::uint32_t> order;
    std::vector<std::uint32_t> row_of;
    bool seen = false;  // in the frame being matched
    // The carried history, swapped with the columns above by commit().
    std::vector<std::uint64_t> next_ids;
    std::vector<std::uint32_t> next_counts;
    std::vector<float> next_x, next_y, next_z;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> sort_scratch;
  };

  // Matches every trailed layer of the frame to its history; layers without a trail are
  // skipped (nullptr in layer_of). A layer gone from the frame loses its history.
  void match(std::span<const ParticleView> layers);
  // The history matched to layers[l] by the last match(), or null.
  [[nodiscard]] const Layer* layer_of(std::size_t l) const noexcept {
    return l < matched_.size() ? matched_[l] : nullptr;
  }
  // Takes the frame matched last as the newest sample of every trailed layer.
  void commit(std::span<const ParticleView> layers);

  [[nodiscard]] bool any(std::span<const ParticleView> layers) const noexcept;

 private:
  std::deque<Layer> layers_;  // a deque: growing it leaves matched_ valid
  std::vector<Layer*> matched_;
};

}  // namespace plume
