#include "effects/cli/csv_dump.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <numeric>

#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {
namespace {

// Rows are gathered in memory and written in blocks of about this many bytes.
constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

template <class Number>
void append(std::string& out, Number value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

}  // namespace

CsvDump::CsvDump(std::FILE* stream, std::filesystem::path name) : stream_(stream), name_(std::move(name)) {
  buffer_ = "step,time,effect,id,x,y,z,vx,vy,vz\n";
  flush();
}

void CsvDump::write_state(const World& world) {
  std::string prefix;
  append(prefix, world.steps_taken());
  prefix += ',';
  append(prefix, world.time());
  prefix += ',';
  for (const ParticleView& layer : world.particles()) write_layer(prefix, layer_label(world, layer), layer);
  flush();
}

std::string CsvDump::layer_label(const World& world, const ParticleView& layer) {
  const std::optional<EffectStats> effect = world.stats(layer.effect);
  const std::string name(layer.effect_name);
  return effect && effect->layers == 1 ? name : name + "/" + std::string(layer.layer_name);
}

void CsvDump::write_layer(const std::string& prefix, const std::string& label, const ParticleView& layer) {
  const std::span<const float> columns[6] = {layer.x, layer.y, layer.z, layer.vx, layer.vy, layer.vz};
  const std::span<const std::uint64_t> serial = layer.id;
  order_.resize(layer.count);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(), [serial](std::size_t a, std::size_t b) { return serial[a] < serial[b]; });
  for (std::size_t i : order_) {
    buffer_ += prefix;
    buffer_ += label;
    buffer_ += ',';
    append(buffer_, serial[i]);
    for (const std::span<const float> column : columns) {
      buffer_ += ',';
      append(buffer_, column[i]);
    }
    buffer_ += '\n';
    if (buffer_.size() >= kFlushBytes) flush();
  }
}

// A failed write stops the run there, with the reason (a full disk, a file size limit)
// while errno still holds it.
void CsvDump::flush() {
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), stream_) != buffer_.size()) {
    throw OutputError("cannot write \"" + name_.string() + "\": " + std::strerror(errno));
  }
  buffer_.clear();
}

}  // namespace plume::cli
