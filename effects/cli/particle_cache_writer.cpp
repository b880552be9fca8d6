#include "effects/cli/particle_cache_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "effects/cache/ply_cache.hpp"
#include "effects/cache/vdb_cache.hpp"
#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {
namespace {

namespace fs = std::filesystem;

// An effect's name as a file name: letters, digits, '-', '_' and '.' kept, the rest '_'.
std::string file_stem(std::string_view effect) {
  std::string stem(effect);
  for (char& c : stem) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                       c == '_' || c == '.';
    if (!plain) c = '_';
  }
  return stem;
}

// The names of the world's effects, each once, in slot order.
std::vector<std::string> effect_names(const World& world) {
  std::vector<std::string> effects;
  for (std::size_t slot = 0; slot < world.slot_count(); ++slot) {
    const std::string name(world.slot_stats(slot).name);
    if (std::find(effects.begin(), effects.end(), name) == effects.end()) effects.push_back(name);
  }
  return effects;
}

}  // namespace

std::string cache_file_name(std::string_view effect, std::uint64_t frame, CacheFormat format) {
  std::string number = std::to_string(frame);
  if (number.size() < 4) number.insert(0, 4 - number.size(), '0');
  return file_stem(effect) + "." + number + "." + std::string(extension(format));
}

ParticleCacheWriter::ParticleCacheWriter(fs::path folder, CacheFormat format, std::uint64_t steps_apart,
                                         std::uint64_t fingerprint)
    : folder_(std::move(folder)), format_(format) {
  frame_.steps_apart = steps_apart;
  frame_.fingerprint = fingerprint;
  std::error_code error;
  fs::create_directories(folder_, error);
  if (error || !fs::is_directory(folder_)) {
    throw OutputError("cannot write the cache folder \"" + folder_.string() + "\": " +
                      (error ? error.message() : std::string("not a folder")));
  }
}

std::string ParticleCacheWriter::file_name(std::string_view effect, std::uint64_t frame) const {
  return cache_file_name(effect, frame, format_);
}

void ParticleCacheWriter::resume(const World& world, std::span<const double> frame_times) {
  keep_existing_ = true;
  if (format_ != CacheFormat::vtk) return;
  for (const std::string& effect : effect_names(world)) {
    for (std::uint64_t frame = 0; frame < frame_times.size(); ++frame) {
      const std::string name = file_name(effect, frame);
      if (fs::exists(folder_ / name)) add_to_index(effect, name, frame_times[frame]);
    }
  }
}

void ParticleCacheWriter::write(const World& world, std::uint64_t frame) {
  // Every effect has a file each frame, an empty one while it has no live particles, so a
  // sequence has no gaps; an effect's layers come in the order the World lists them.
  for (const std::string& effect : effect_names(world)) {
    if (keep_existing_ && fs::exists(folder_ / file_name(effect, frame))) {
      if (format_ == CacheFormat::vtk) add_to_index(effect, file_name(effect, frame), world.time());
      continue;
    }
    frame_.reset(effect, world.time(), world.steps_taken());
    for (const ParticleView& view : world.particles()) {
      if (view.effect_name == effect) frame_.append(view);
    }
    write_frame(frame_, frame);
  }
}

void ParticleCacheWriter::write_frame(const CacheFrame& frame, std::uint64_t number) {
  const std::string name = file_name(frame.effect, number);
  AtomicOutputFile file(folder_ / name);
  switch (format_) {
    case CacheFormat::ply: write_ply(frame, file.stream()); break;
    case CacheFormat::vtk: write_vtp(frame, file.stream()); break;
    case CacheFormat::vdb:
      // OpenVDB writes the file itself, at the temporary's path; the stream stays empty.
      try {
        write_vdb(frame, file.temporary_path());
      } catch (const std::runtime_error& error) {
        throw OutputError("cannot write \"" + (folder_ / name).string() + "\": " + error.what());
      }
      break;
  }
  file.commit();
  if (format_ == CacheFormat::vtk) add_to_index(frame.effect, name, frame.time);
}

void ParticleCacheWriter::add_to_index(std::string_view effect, const std::string& file, double time) {
  auto index = std::find_if(indexes_.begin(), indexes_.end(), [&](const Index& i) { return i.effect == effect; });
  if (index == indexes_.end()) index = indexes_.insert(indexes_.end(), Index{std::string(effect), {}});
  index->entries.push_back({file, time});
  write_index(*index);
}

void ParticleCacheWriter::write_index(const Index& index) {
  AtomicOutputFile file(folder_ / (file_stem(index.effect) + ".pvd"));
  write_pvd(index.entries, file.stream());
  file.commit();
}

}  // namespace plume::cli
