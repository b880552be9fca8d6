#pragma once
// Reading an 8- or 16-bit grey PNG as levels in [0, 1] (libpng), for height fields.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace plume {

struct GreyImage {
  std::size_t width = 0, height = 0;
  std::vector<float> levels;  // height rows of width levels, top row first, 0 black to 1 white
};

// Throws std::runtime_error with a message that names the file: unreadable, not a PNG, or
// not 8- or 16-bit grey.
GreyImage read_grey_png(const std::filesystem::path& path);

}  // namespace plume
