#pragma once
// A contact sheet: evenly spaced frames of a clip, shrunk and laid out in a grid, in one
// image. Tiles are the frames shrunk by a whole factor (a box filter) to at most
// kTileWidth pixels wide, kColumns to a row, the first and last frames always among them.
#include <cstddef>
#include <vector>

#include "effects/render/image.hpp"

namespace plume {

class ContactSheet {
 public:
  static constexpr std::size_t kMaxTiles = 12;
  static constexpr std::size_t kColumns = 4;
  static constexpr int kTileWidth = 320;
  static constexpr int kGap = 4;  // pixels between tiles and round the edge

  // For a clip of `frames` frames (>= 1) of width x height pixels.
  ContactSheet(std::size_t frames, int width, int height);

  // Whether frame i (0-based) is one of the tiles.
  [[nodiscard]] bool wants(std::size_t frame) const noexcept;
  // Shrinks frame i into its tile; frames not wanted are ignored.
  void add(std::size_t frame, const Image& image);

  [[nodiscard]] const Image& image() const noexcept { return sheet_; }
  [[nodiscard]] std::size_t tiles() const noexcept { return picks_.size(); }

 private:
  std::vector<std::size_t> picks_;  // the frames shown, increasing
  int factor_;
  int tile_width_;
  int tile_height_;
  Image sheet_;
};

}  // namespace plume
