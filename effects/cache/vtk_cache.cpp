#include "effects/cache/vtk_cache.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>

namespace plume {
namespace {

static_assert(std::endian::native == std::endian::little, "VTK caches are written in the machine's byte order");

// One appended array: its XML declaration and where its bytes come from.
struct Array {
  const char* type;
  const char* name;
  int components;
  std::size_t bytes;
};

// Text safe inside an attribute value.
std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Text safe inside an XML comment, which may not hold "--".
std::string comment_safe(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  return out;
}

// The appended block of one array: its byte count (header_type UInt64), then the bytes.
void write_block(std::FILE* out, const void* data, std::uint64_t bytes) {
  std::fwrite(&bytes, sizeof bytes, 1, out);
  if (bytes != 0) std::fwrite(data, 1, bytes, out);
}

// Interleaves columns into tuples (x y z, or r g b a) in blocks and writes them as one array.
void write_tuples(std::FILE* out, std::span<const std::vector<float>* const> columns, std::size_t rows) {
  const std::uint64_t bytes = rows * columns.size() * sizeof(float);
  std::fwrite(&bytes, sizeof bytes, 1, out);
  constexpr std::size_t kBlockRows = 4096;
  std::vector<float> block(kBlockRows * columns.size());
  for (std::size_t first = 0; first < rows; first += kBlockRows) {
    const std::size_t last = std::min(rows, first + kBlockRows);
    std::size_t k = 0;
    for (std::size_t i = first; i < last; ++i) {
      for (const std::vector<float>* column : columns) block[k++] = (*column)[i];
    }
    std::fwrite(block.data(), sizeof(float), k, out);
  }
}

// Writes 0, 1, ..., n-1 (or 1, ..., n) as Int64, the vertex cells' connectivity and offsets.
void write_counting(std::FILE* out, std::size_t rows, std::int64_t from) {
  const std::uint64_t bytes = rows * sizeof(std::int64_t);
  std::fwrite(&bytes, sizeof bytes, 1, out);
  constexpr std::size_t kBlock = 4096;
  std::int64_t block[kBlock];
  for (std::size_t first = 0; first < rows; first += kBlock) {
    const std::size_t last = std::min(rows, first + kBlock);
    for (std::size_t i = first; i < last; ++i) block[i - first] = from + static_cast<std::int64_t>(i);
    std::fwrite(block, sizeof(std::int64_t), last - first, out);
  }
}

}  // namespace

void write_vtp(const CacheFrame& frame, std::FILE* out) {
  const std::size_t n = frame.rows();
  // Declared in the order their blocks follow in the appended data.
  const Array arrays[] = {
      {"Float32", "position", 3, n * 3 * sizeof(float)}, {"Float32", "velocity", 3, n * 3 * sizeof(float)},
      {"Float32", "colour", 4, n * 4 * sizeof(float)},   {"Float32", "size", 1, n * sizeof(float)},
      {"Float32", "age", 1, n * sizeof(float)},          {"UInt64", "id", 1, n * sizeof(std::uint64_t)},
      {"UInt8", "layer", 1, n},                          {"Int64", "connectivity", 1, n * sizeof(std::int64_t)},
      {"Int64", "offsets", 1, n * sizeof(std::int64_t)}};
  std::size_t offsets[std::size(arrays)];
  std::size_t offset = 0;
  for (std::size_t a = 0; a < std::size(arrays); ++a) {
    offsets[a] = offset;
    offset += sizeof(std::uint64_t) + arrays[a].bytes;
  }
  const auto declare = [&](std::size_t a) {
    return "        <DataArray type=\"" + std::string(arrays[a].type) + "\" Name=\"" + arrays[a].name +
           "\" NumberOfComponents=\"" + std::to_string(arrays[a].components) + "\" format=\"appended\" offset=\"" +
           std::to_string(offsets[a]) + "\"/>\n";
  };

  char time[64];
  std::snprintf(time, sizeof time, "%.17g", frame.time);
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<!-- plume cache: effect " + comment_safe(frame.effect) + ", step " + std::to_string(frame.step);
  for (std::size_t l = 0; l < frame.layers.size(); ++l) {
    xml += ", layer " + std::to_string(l) + " " + comment_safe(frame.layers[l]);
  }
  xml += " -->\n";
  xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  xml += "  <PolyData>\n    <FieldData>\n";
  xml += "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" +
         std::string(time) + "</DataArray>\n    </FieldData>\n";
  xml += "    <Piece Name=\"" + escaped(frame.effect) + "\" NumberOfPoints=\"" + std::to_string(n) +
         "\" NumberOfVerts=\"" + std::to_string(n) +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  xml += "      <Points>\n" + declare(0) + "      </Points>\n";
  xml += "      <PointData Vectors=\"velocity\" Scalars=\"age\">\n";
  for (std::size_t a = 1; a <= 6; ++a) xml += declare(a);
  xml += "      </PointData>\n      <Verts>\n" + declare(7) + declare(8) + "      </Verts>\n";
  xml += "    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  std::fwrite(xml.data(), 1, xml.size(), out);

  const std::vector<float>* const position[] = {&frame.x, &frame.y, &frame.z};
  const std::vector<float>* const velocity[] = {&frame.vx, &frame.vy, &frame.vz};
  const std::vector<float>* const colour[] = {&frame.red, &frame.green, &frame.blue, &frame.alpha};
  write_tuples(out, position, n);
  write_tuples(out, velocity, n);
  write_tuples(out, colour, n);
  write_block(out, frame.size.data(), n * sizeof(float));
  write_block(out, frame.age.data(), n * sizeof(float));
  write_block(out, frame.id.data(), n * sizeof(std::uint64_t));
  write_block(out, frame.layer.data(), n);
  write_counting(out, n, 0);
  write_counting(out, n, 1);
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  std::fwrite(tail.data(), 1, tail.size(), out);
}

void write_pvd(const std::vector<PvdEntry>& entries, std::FILE* out) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                    "  <Collection>\n";
  for (const PvdEntry& entry : entries) {
    char time[64];
    std::snprintf(time, sizeof time, "%.17g", entry.time);
    xml += "    <DataSet timestep=\"" + std::string(time) + "\" group=\"\" part=\"0\" file=\"" + escaped(entry.file) +
           "\"/>\n";
  }
  xml += "  </Collection>\n</VTKFile>\n";
  std::fwrite(xml.data(), 1, xml.size(), out);
}

}  // namespace plume
