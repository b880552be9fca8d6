#include "effects/cache/cache_frame.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace plume {

void CacheFrame::reset(std::string_view effect_name, double t, std::uint64_t step_number) {
  effect = effect_name;
  time = t;
  step = step_number;
  layers.clear();
  layer_start.assign(1, 0);
  for (std::vector<float>* column : {&x, &y, &z, &vx, &vy, &vz, &red, &green, &blue, &alpha, &size, &age}) column->clear();
  id.clear();
  layer.clear();
}

void CacheFrame::append(const ParticleView& view) {
  if (layers.size() >= 255) throw std::length_error("a cache frame holds at most 255 layers");
  const auto index = static_cast<std::uint8_t>(layers.size());
  layers.emplace_back(view.layer_name);

  std::vector<std::size_t> order(view.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&view](std::size_t a, std::size_t b) { return view.id[a] < view.id[b]; });

  // A column the layer lacks reads as its default.
  const auto copy = [&order](std::vector<float>& to, std::span<const float> from, float absent) {
    for (const std::size_t i : order) to.push_back(from.empty() ? absent : from[i]);
  };
  copy(x, view.x, 0.0f);
  copy(y, view.y, 0.0f);
  copy(z, view.z, 0.0f);
  copy(vx, view.vx, 0.0f);
  copy(vy, view.vy, 0.0f);
  copy(vz, view.vz, 0.0f);
  copy(red, view.red, 1.0f);
  copy(green, view.green, 1.0f);
  copy(blue, view.blue, 1.0f);
  copy(alpha, view.alpha, 1.0f);
  copy(size, view.size, 1.0f);
  copy(age, view.age, 0.0f);
  for (const std::size_t i : order) id.push_back(view.id[i]);
  layer.insert(layer.end(), order.size(), index);
  layer_start.push_back(id.size());
}

}  // namespace plume
