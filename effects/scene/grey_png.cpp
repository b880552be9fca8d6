#include "effects/scene/grey_png.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace plume {
namespace {

constexpr std::size_t kMessageSize = 256;

extern "C" void on_grey_png_error(png_structp png, png_const_charp text) {
  char* message = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(message, kMessageSize, "%s", text);
  png_longjmp(png, 1);
}

extern "C" void on_grey_png_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp back here: this function holds no object with a
// destructor (the buffers belong to the caller), so the jump skips nothing. Returns false
// with `message` set on failure.
bool decode(std::FILE* file, GreyImage& image, std::vector<unsigned char>& row, char* message) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, message, on_grey_png_error, on_grey_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_init_io(png, file);
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (colour != PNG_COLOR_TYPE_GRAY || (depth != 8 && depth != 16)) {
    std::snprintf(message, kMessageSize, "expected an 8- or 16-bit grey PNG, got colour type %d at %d bits", colour,
                  depth);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  image.width = png_get_image_width(png, info);
  image.height = png_get_image_height(png, info);
  row.resize(png_get_rowbytes(png, info));
  image.levels.resize(image.width * image.height);
  for (std::size_t y = 0; y < image.height; ++y) {
    png_read_row(png, row.data(), nullptr);
    float* levels = image.levels.data() + y * image.width;
    for (std::size_t x = 0; x < image.width; ++x) {
      // 16-bit samples are big-endian in a PNG.
      levels[x] = depth == 8 ? static_cast<float>(row[x]) / 255.0f
                             : static_cast<float>(row[2 * x] << 8 | row[2 * x + 1]) / 65535.0f;
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

GreyImage read_grey_png(const std::filesystem::path& path) {
  const auto fail = [&](const char* why) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on a chain of string +.
    std::string message = "\"";
    message += path.string();
    message += "\": ";
    message += why;
    return std::runtime_error(message);
  };
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) throw fail(std::strerror(errno));
  GreyImage image;
  std::vector<unsigned char> row;
  char message[kMessageSize] = "out of memory";
  const bool read = decode(file, image, row, message);
  std::fclose(file);
  if (!read) throw fail(message);
  return image;
}

}  // namespace plume
