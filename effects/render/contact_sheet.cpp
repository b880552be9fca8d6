#include "effects/render/contact_sheet.hpp"

#include <algorithm>

namespace plume {
namespace {

constexpr std::uint8_t kGapGrey = 40;

}  // namespace

ContactSheet::ContactSheet(std::size_t frames, int width, int height)
    : factor_(std::max(1, (width + kTileWidth - 1) / kTileWidth)),
      tile_width_(std::max(1, width / factor_)),
      tile_height_(std::max(1, height / factor_)) {
  const std::size_t count = std::min(frames, kMaxTiles);
  for (std::size_t i = 0; i < count; ++i) {
    // Frame round(i (frames - 1) / (count - 1)): first and last included, evenly between.
    const std::size_t pick =
        count == 1 ? 0 : (i * (frames - 1) * 2 + (count - 1)) / ((count - 1) * 2);
    picks_.push_back(pick);
  }
  const auto columns = static_cast<int>(std::min(count, kColumns));
  const auto rows = static_cast<int>((count + kColumns - 1) / kColumns);
  sheet_ = Image(columns * tile_width_ + (columns + 1) * kGap, rows * tile_height_ + (rows + 1) * kGap);
  std::fill(sheet_.rgb.begin(), sheet_.rgb.end(), kGapGrey);
}

bool ContactSheet::wants(std::size_t frame) const noexcept {
  return std::binary_search(picks_.begin(), picks_.end(), frame);
}

void ContactSheet::add(std::size_t frame, const Image& image) {
  const auto at = std::lower_bound(picks_.begin(), picks_.end(), frame);
  if (at == picks_.end() || *at != frame) return;
  const auto tile = static_cast<int>(at - picks_.begin());
  const int left = kGap + (tile % static_cast<int>(kColumns)) * (tile_width_ + kGap);
  const int top = kGap + (tile / static_cast<int>(kColumns)) * (tile_height_ + kGap);
  const int area = factor_ * factor_;
  for (int ty = 0; ty < tile_height_; ++ty) {
    for (int tx = 0; tx < tile_width_; ++tx) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor_; ++dy) {
        for (int dx = 0; dx < factor_; ++dx) {
          const std::uint8_t* p = image.pixel(tx * factor_ + dx, ty * factor_ + dy);
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      }
      std::uint8_t* out = sheet_.pixel(left + tx, top + ty);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
    }
  }
}

}  // namespace plume
