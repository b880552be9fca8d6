#include "effects/cache/ply_cache.hpp"

#include <bit>
#include <cstring>
#include <string>
#include <vector>

namespace plume {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY caches are written in the machine's byte order");

// Bytes of one vertex: 12 floats, a double and a byte.
constexpr std::size_t kVertexBytes = 12 * sizeof(float) + sizeof(double) + 1;

template <class T>
char* put(char* at, T value) {
  std::memcpy(at, &value, sizeof value);
  return at + sizeof value;
}

}  // namespace

void write_ply(const CacheFrame& frame, std::FILE* out) {
  std::string header = "ply\nformat binary_little_endian 1.0\n";
  char line[160];
  std::snprintf(line, sizeof line, "comment plume cache step %llu time %.17g\n",
                static_cast<unsigned long long>(frame.step), frame.time);
  header += "comment effect " + frame.effect + "\n" + line;
  for (std::size_t l = 0; l < frame.layers.size(); ++l) {
    header += "comment layer " + std::to_string(l) + " " + frame.layers[l] + "\n";
  }
  header += "element vertex " + std::to_string(frame.rows()) + "\n";
  for (const char* name : {"x", "y", "z", "vx", "vy", "vz", "red", "green", "blue", "alpha", "size", "age"}) {
    header += std::string("property float ") + name + "\n";
  }
  header += "property double id\nproperty uchar layer\nend_header\n";
  std::fwrite(header.data(), 1, header.size(), out);

  // Rows in blocks, so a million particles need no second copy of the frame.
  constexpr std::size_t kBlockRows = 4096;
  std::vector<char> block(kBlockRows * kVertexBytes);
  for (std::size_t first = 0; first < frame.rows(); first += kBlockRows) {
    const std::size_t last = std::min(frame.rows(), first + kBlockRows);
    char* at = block.data();
    for (std::size_t i = first; i < last; ++i) {
      for (const std::vector<float>* column : {&frame.x, &frame.y, &frame.z, &frame.vx, &frame.vy, &frame.vz, &frame.red,
                                               &frame.green, &frame.blue, &frame.alpha, &frame.size, &frame.age}) {
        at = put(at, (*column)[i]);
      }
      at = put(at, static_cast<double>(frame.id[i]));
      at = put(at, frame.layer[i]);
    }
    std::fwrite(block.data(), 1, static_cast<std::size_t>(at - block.data()), out);
  }
}

}  // namespace plume
