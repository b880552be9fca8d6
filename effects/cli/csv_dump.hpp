#pragma once
// Particle state as CSV, one row per live particle:
//   step,time,effect,id,x,y,z,vx,vy,vz
// effect is the effect's name, or "name/layer" for an effect of several pools ("show/sparks").
// id is the particle's spawn serial and rows of an effect come in serial order, so dumps
// of the same state compare equal line by line. Numbers are written in the shortest form
// that reads back to the same bits (std::to_chars).
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <plume/world.hpp>

namespace plume::cli {

class CsvDump {
 public:
  // Writes the header line to `stream`, the file `name`.
  CsvDump(std::FILE* stream, std::filesystem::path name);

  // Appends the world's current state; a failed write throws OutputError naming the file
  // and the reason.
  void write_state(const World& world);

 private:
  static std::string layer_label(const World& world, const ParticleView& layer);
  void write_layer(const std::string& prefix, const std::string& label, const ParticleView& layer);
  void flush();

  std::FILE* stream_;
  std::filesystem::path name_;
  std::string buffer_;
  std::vector<std::size_t> order_;
};

}  // namespace plume::cli
