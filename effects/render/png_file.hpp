#pragma once
// 8-bit RGB PNG files through libpng.
#include <cstdio>
#include <filesystem>

#include "effects/render/image.hpp"

namespace plume {

// Writes `image` as a PNG to `file`, flushed and left open. Throws RenderError naming
// `name` and the reason when it fails ("No space left on device", "File too large").
void write_png(std::FILE* file, const Image& image, const std::filesystem::path& name);

// Reads a PNG as 8-bit RGB (any PNG libpng reads, converted). Throws RenderError naming the
// file when it cannot.
Image read_png(const std::filesystem::path& path);

}  // namespace plume
