#include "effects/cache/ply_cache.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "effects/cache/cache_error.hpp"
#include "effects/checkpoint/fnv1a.hpp"

namespace plume {
namespace {

static_assert(std::endian::native == std::endian::little, "PLY caches are written in the machine's byte order");

constexpr const char* kFloatNames[] = {"x", "y", "z", "vx", "vy", "vz", "red", "green", "blue", "alpha", "size", "age"};

// Bytes of one vertex: 12 floats, a double, a byte and a uint.
constexpr std::size_t kVertexBytes = 12 * sizeof(float) + sizeof(double) + 1 + sizeof(std::uint32_t);

template <class T>
char* put(char* at, T value) {
  std::memcpy(at, &value, sizeof value);
  return at + sizeof value;
}

template <class T>
const char* get(const char* at, T& value) {
  std::memcpy(&value, at, sizeof value);
  return at + sizeof value;
}

std::vector<std::vector<float>*> float_columns(CacheFrame& f) {
  return {&f.x, &f.y, &f.z, &f.vx, &f.vy, &f.vz, &f.red, &f.green, &f.blue, &f.alpha, &f.size, &f.age};
}

// Row i as its vertex bytes, at `at`; returns the end.
char* put_vertex(const CacheFrame& frame, std::size_t i, char* at) {
  for (const std::vector<float>* column : {&frame.x, &frame.y, &frame.z, &frame.vx, &frame.vy, &frame.vz, &frame.red,
                                           &frame.green, &frame.blue, &frame.alpha, &frame.size, &frame.age}) {
    at = put(at, (*column)[i]);
  }
  at = put(at, static_cast<double>(frame.id[i]));
  at = put(at, frame.layer[i]);
  return put(at, frame.pool_index[i]);
}

// Calls `use` with the vertex bytes in blocks, so a million particles need no second
// copy of the frame.
template <class Use>
void for_each_block(const CacheFrame& frame, Use use) {
  constexpr std::size_t kBlockRows = 4096;
  std::vector<char> block(kBlockRows * kVertexBytes);
  for (std::size_t first = 0; first < frame.rows(); first += kBlockRows) {
    const std::size_t last = std::min(frame.rows(), first + kBlockRows);
    char* at = block.data();
    for (std::size_t i = first; i < last; ++i) at = put_vertex(frame, i, at);
    use(std::span<const char>(block.data(), static_cast<std::size_t>(at - block.data())));
  }
}

std::uint64_t fnv1a_chars(std::span<const char> bytes, std::uint64_t h) {
  return fnv1a(std::string_view(bytes.data(), bytes.size()), h);
}

// The header as write_ply lays it out, line by line, with the FNV-1a hash of the vertex
// bytes (a damaged particle is found); read_ply compares against it.
std::string header_of(const CacheFrame& frame, std::uint64_t checksum) {
  std::string header = "ply\nformat binary_little_endian 1.0\n";
  char line[160];
  std::snprintf(line, sizeof line, "comment plume cache step %llu time %.17g\n",
                static_cast<unsigned long long>(frame.step), frame.time);
  header += "comment effect " + frame.effect + "\n" + line;
  std::snprintf(line, sizeof line, "comment plume run every %llu fingerprint %016llx\n",
                static_cast<unsigned long long>(frame.steps_apart), static_cast<unsigned long long>(frame.fingerprint));
  header += line;
  std::snprintf(line, sizeof line, "comment plume checksum %016llx\n", static_cast<unsigned long long>(checksum));
  header += line;
  for (std::size_t l = 0; l < frame.layers.size(); ++l) {
    header += "comment layer " + std::to_string(l) + " " + frame.layers[l] + "\n";
  }
  header += "element vertex " + std::to_string(frame.rows()) + "\n";
  for (const char* name : kFloatNames) header += std::string("property float ") + name + "\n";
  header += "property double id\nproperty uchar layer\nproperty uint pool_index\nend_header\n";
  return header;
}

// The text after `prefix` on a header line, or nothing when the line does not start so.
bool after(std::string_view line, std::string_view prefix, std::string_view& rest) {
  if (line.substr(0, prefix.size()) != prefix) return false;
  rest = line.substr(prefix.size());
  return true;
}

template <class T>
bool number(std::string_view text, T& value, int base = 10) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  return error == std::errc{} && end == text.data() + text.size();
}

}  // namespace

void write_ply(const CacheFrame& frame, std::FILE* out) {
  // The checksum goes first, in the header: the rows are laid out twice, hashed, then written.
  std::uint64_t checksum = kFnvOffset;
  for_each_block(frame, [&](std::span<const char> bytes) { checksum = fnv1a_chars(bytes, checksum); });
  const std::string header = header_of(frame, checksum);
  std::fwrite(header.data(), 1, header.size(), out);
  for_each_block(frame, [&](std::span<const char> bytes) { std::fwrite(bytes.data(), 1, bytes.size(), out); });
}

void read_ply(const std::filesystem::path& path, CacheFrame& frame) {
  const auto refuse = [&](const std::string& what) -> void {
    throw CacheError("cache \"" + path.string() + "\": " + what);
  };
  // The whole file in one read, its size asked first (a frame is megabytes).
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) refuse(std::string("cannot be read: ") + std::strerror(errno));
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in || in.peek() != std::char_traits<char>::eof()) refuse("cannot be read whole");
  const std::size_t end = bytes.find("end_header\n");
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos) refuse("not a Plume PLY cache (no PLY header)");

  // The header's values, read line by line; then the whole header must be the one
  // write_ply writes for them, so any other layout or a damaged line is refused.
  frame.reset("", 0.0, 0);
  std::size_t vertices = 0;
  std::uint64_t checksum = 0;
  std::string_view header(bytes.data(), end);
  while (!header.empty()) {
    const std::size_t newline = header.find('\n');
    const std::string_view line = header.substr(0, newline);
    header.remove_prefix(newline == std::string_view::npos ? header.size() : newline + 1);
    std::string_view rest;
    if (after(line, "comment effect ", rest)) {
      frame.effect = rest;
    } else if (after(line, "comment plume cache step ", rest)) {
      const std::size_t space = rest.find(" time ");
      const std::string time(rest.substr(space == std::string_view::npos ? rest.size() : space + 6));
      char* time_end = nullptr;
      frame.time = std::strtod(time.c_str(), &time_end);
      if (space == std::string_view::npos || !number(rest.substr(0, space), frame.step) || time.empty() ||
          *time_end != '\0') {
        refuse("a damaged header line \"" + std::string(line) + "\"");
      }
    } else if (after(line, "comment plume run every ", rest)) {
      const std::size_t space = rest.find(" fingerprint ");
      if (space == std::string_view::npos || !number(rest.substr(0, space), frame.steps_apart) ||
          !number(rest.substr(space + 13), frame.fingerprint, 16)) {
        refuse("a damaged header line \"" + std::string(line) + "\"");
      }
    } else if (after(line, "comment plume checksum ", rest)) {
      if (!number(rest, checksum, 16)) refuse("a damaged header line \"" + std::string(line) + "\"");
    } else if (after(line, "comment layer ", rest)) {
      const std::size_t space = rest.find(' ');
      if (space == std::string_view::npos || frame.layers.size() >= 255) refuse("a damaged layer line");
      frame.layers.emplace_back(rest.substr(space + 1));
    } else if (after(line, "element vertex ", rest)) {
      if (!number(rest, vertices)) refuse("a damaged vertex count \"" + std::string(line) + "\"");
    }
  }
  const std::size_t data = end + std::strlen("end_header\n");
  // Checked before the header is rebuilt for comparison, which sizes the columns from it.
  if (vertices > (bytes.size() - data) / kVertexBytes) {
    refuse("truncated: " + std::to_string(vertices) + " particles need " + std::to_string(vertices * kVertexBytes) +
           " bytes after the header, it has " + std::to_string(bytes.size() - data));
  }
  for (std::vector<float>* column : float_columns(frame)) column->resize(vertices);
  frame.id.resize(vertices);
  frame.layer.resize(vertices);
  frame.pool_index.resize(vertices);
  if (std::string_view(bytes.data(), data) != header_of(frame, checksum)) {
    refuse("not a Plume PLY cache of this version (its header differs from the one Plume writes)");
  }
  if (bytes.size() - data != vertices * kVertexBytes) {
    refuse(std::to_string(bytes.size() - data - vertices * kVertexBytes) + " bytes after the last particle");
  }
  if (fnv1a_chars(std::span<const char>(bytes.data() + data, bytes.size() - data), kFnvOffset) != checksum) {
    refuse("damaged: its particles do not match the header's checksum");
  }

  const char* at = bytes.data() + data;
  const std::vector<std::vector<float>*> columns = float_columns(frame);
  for (std::size_t i = 0; i < vertices; ++i) {
    for (std::vector<float>* column : columns) at = get(at, (*column)[i]);
    double id = 0.0;
    at = get(at, id);
    at = get(at, frame.layer[i]);
    at = get(at, frame.pool_index[i]);
    // Rows come layer after layer: each layer's are one run, in layer order.
    if (frame.layer[i] >= frame.layers.size() || (i > 0 && frame.layer[i] < frame.layer[i - 1]) ||
        !(id >= 0.0 && id < 0x1p53)) {
      refuse("corrupt: particle " + std::to_string(i) + " has a bad layer or id");
    }
    frame.id[i] = static_cast<std::uint64_t>(id);
  }
  frame.layer_start.assign(1, 0);
  for (std::size_t l = 0; l < frame.layers.size(); ++l) {
    const auto last = std::upper_bound(frame.layer.begin(), frame.layer.end(), static_cast<std::uint8_t>(l));
    frame.layer_start.push_back(static_cast<std::size_t>(last - frame.layer.begin()));
  }
}

}  // namespace plume
