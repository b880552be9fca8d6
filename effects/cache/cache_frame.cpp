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
  pool_index.clear();
}

void CacheFrame::append(const ParticleView& view) {
  if (layers.size() >= 255) throw std::length_error("a cache frame holds at most 255 layers");
  const auto index = static_cast<std::uint8_t>(layers.size());
  layers.emplace_back(view.layer_name);

  std::vector<std::size_t> order(view.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&view](std::size_t a, std::size_t b) { return view.id[a] < view.id[b]; });

  // Each column beside the view's, and what it reads as where the layer lacks it.
  const struct {
    std::vector<float>* to;
    std::span<const float> from;
    float absent;
  } columns[] = {{&x, view.x, 0.0f},         {&y, view.y, 0.0f},         {&z, view.z, 0.0f},
                 {&vx, view.vx, 0.0f},       {&vy, view.vy, 0.0f},       {&vz, view.vz, 0.0f},
                 {&red, view.red, 1.0f},     {&green, view.green, 1.0f}, {&blue, view.blue, 1.0f},
                 {&alpha, view.alpha, 1.0f}, {&size, view.size, 1.0f},   {&age, view.age, 0.0f}};
  for (const auto& column : columns) {
    for (const std::size_t i : order) column.to->push_back(column.from.empty() ? column.absent : column.from[i]);
  }
  for (const std::size_t i : order) id.push_back(view.id[i]);
  for (const std::size_t i : order) pool_index.push_back(static_cast<std::uint32_t>(i));
  layer.insert(layer.end(), order.size(), index);
  layer_start.push_back(id.size());
}

}  // namespace plume
