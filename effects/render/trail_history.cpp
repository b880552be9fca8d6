#include "effects/render/trail_history.hpp"

#include <algorithm>

#include "core/parallel.hpp"
#include "effects/scene/trail_values.hpp"

namespace plume {
namespace {

// Rows per task when carrying history: each row copies up to 3 x 63 floats.
constexpr std::size_t kRowGrain = 2048;

template <class T>
void grow(std::vector<T>& column, std::size_t n) {
  if (column.size() < n) column.resize(n);
}

}  // namespace

bool TrailHistory::any(std::span<const ParticleView> layers) const noexcept {
  return std::any_of(layers.begin(), layers.end(), [](const ParticleView& v) { return v.trail.length >= 2; });
}

void TrailHistory::match(std::span<const ParticleView> layers) {
  matched_.assign(layers.size(), nullptr);
  for (Layer& layer : layers_) layer.seen = false;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const ParticleView& view = layers[l];
    if (view.trail.length < 2 || view.id.size() < view.count) continue;
    const auto same = [&](const Layer& h) { return h.effect == view.effect && h.name == view.layer_name; };
    auto found = std::find_if(layers_.begin(), layers_.end(), same);
    if (found == layers_.end()) {
      // A spare layer's buffers are reused before any new one is made.
      found = std::find_if(layers_.begin(), layers_.end(), [](const Layer& h) { return h.name.empty(); });
      if (found == layers_.end()) found = layers_.emplace(layers_.end());
      found->effect = view.effect;
      found->name = std::string(view.layer_name);
      found->rows = 0;
      found->frames = 0;
    }
    Layer& h = *found;
    const std::uint32_t ring = trail_points(view.trail) - 1;
    if (h.ring != ring) {  // a new length starts the trail over
      h.ring = ring;
      h.rows = 0;
      h.frames = 0;
    }
    h.seen = true;
    matched_[l] = &h;

    // This frame's particles in ascending id; ids are unique, so the order is total.
    const std::size_t n = view.count;
    grow(h.sort_scratch, n);
    for (std::size_t i = 0; i < n; ++i) h.sort_scratch[i] = {view.id[i], static_cast<std::uint32_t>(i)};
    std::sort(h.sort_scratch.begin(), h.sort_scratch.begin() + static_cast<std::ptrdiff_t>(n));
    grow(h.order, n);
    grow(h.row_of, n);
    // Merge with the previous rows, both ascending: a particle absent before is new.
    std::size_t r = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint64_t id = h.sort_scratch[k].first;
      while (r < h.rows && h.ids[r] < id) ++r;
      h.order[k] = h.sort_scratch[k].second;
      h.row_of[k] = static_cast<std::uint32_t>(r < h.rows && h.ids[r] == id ? r : h.rows);
    }
  }
  // A layer gone from the frame has no live particles left: its history ends.
  for (Layer& layer : layers_) {
    if (!layer.seen) {
      layer.name.clear();
      layer.rows = 0;
      layer.frames = 0;
    }
  }
}

void TrailHistory::commit(std::span<const ParticleView> layers) {
  for (std::size_t l = 0; l < layers.size() && l < matched_.size(); ++l) {
    Layer* found = matched_[l];
    if (found == nullptr) continue;
    Layer& h = *found;
    const ParticleView& view = layers[l];
    const std::size_t n = view.count;
    const std::size_t ring = h.ring;
    grow(h.next_ids, n);
    grow(h.next_counts, n);
    grow(h.next_x, n * ring);
    grow(h.next_y, n * ring);
    grow(h.next_z, n * ring);
    const std::size_t slot = h.frames % ring;
    const Layer& c = h;
    parallel_blocks(n, kRowGrain, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k != end; ++k) {
        const std::size_t i = c.order[k];
        const std::size_t old = c.row_of[k];
        float* x = h.next_x.data() + k * ring;
        float* y = h.next_y.data() + k * ring;
        float* z = h.next_z.data() + k * ring;
        std::uint32_t count = 0;
        if (old < c.rows) {
          std::copy_n(c.x.data() + old * ring, ring, x);
          std::copy_n(c.y.data() + old * ring, ring, y);
          std::copy_n(c.z.data() + old * ring, ring, z);
          count = c.counts[old];
        }
        x[slot] = view.x[i];
        y[slot] = view.y[i];
        z[slot] = view.z[i];
        h.next_ids[k] = view.id[i];
        h.next_counts[k] = std::min<std::uint32_t>(count + 1, static_cast<std::uint32_t>(ring));
      }
    });
    std::swap(h.ids, h.next_ids);
    std::swap(h.counts, h.next_counts);
    std::swap(h.x, h.next_x);
    std::swap(h.y, h.next_y);
    std::swap(h.z, h.next_z);
    h.rows = n;
    ++h.frames;
  }
}

}  // namespace plume
