#include "effects/render/png_file.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>

#include "effects/render/render_error.hpp"

namespace plume {

namespace {

// zlib's level 1 on unfiltered rows: measured on showcase frames (dark sky, soft sprites)
// 2.5 times faster than level 2 with libpng's adaptive filters, and the files come out
// about 8% smaller. Lossless either way: only the encoding differs.
constexpr int kCompressionLevel = 1;
constexpr std::size_t kMessageSize = 256;

extern "C" void on_png_error(png_structp png, png_const_charp text) {
  char* message = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(message, kMessageSize, "%s", text);
  png_longjmp(png, 1);
}

extern "C" void on_png_warning(png_structp, png_const_charp) {}

// Writes through stdio itself rather than libpng's png_init_io(), whose failure says only
// "Write Error": a short write is reported with the OS's reason while errno holds it.
extern "C" void on_png_write(png_structp png, png_bytep data, png_size_t size) {
  if (std::fwrite(data, 1, size, static_cast<std::FILE*>(png_get_io_ptr(png))) != size) {
    png_error(png, std::strerror(errno));
  }
}

extern "C" void on_png_flush(png_structp png) {
  if (std::fflush(static_cast<std::FILE*>(png_get_io_ptr(png))) != 0) png_error(png, std::strerror(errno));
}

// libpng reports errors by longjmp back here: this function holds no object with a
// destructor, so the jump skips nothing. Returns false with `message` set on failure.
bool encode(std::FILE* file, const Image& image, char* message) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, message, on_png_error, on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, file, on_png_write, on_png_flush);
  png_set_compression_level(png, kCompressionLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, image.pixel(0, y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_png(std::FILE* file, const Image& image, const std::filesystem::path& name) {
  char message[kMessageSize] = "out of memory";
  bool written = encode(file, image, message);
  // What stdio still buffers goes now, so a full disk is this function's error too.
  if (written && std::fflush(file) != 0) {
    std::snprintf(message, kMessageSize, "%s", std::strerror(errno));
    written = false;
  }
  if (!written) throw RenderError("cannot write PNG \"" + name.string() + "\": " + message);
}

Image read_png(const std::filesystem::path& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError("cannot read PNG \"" + path.string() + "\": " + message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr) == 0) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError("cannot read PNG \"" + path.string() + "\": " + message);
  }
  return image;
}

}  // namespace plume
