#pragma once
// ParticleCacheWriter: `plume simulate --cache DIR` — a file per effect per cached frame,
// DIR/<effect>.<frame>.<vdb|ply|vtp> (frame numbers of at least four digits), each written
// under a temporary name and renamed into place whole; for VTK also DIR/<effect>.pvd, the
// collection ParaView opens as one time series, rewritten after every frame so that it
// lists exactly the frames on disk.
#include <cstdint>
#include <span>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <plume/world.hpp>

#include "effects/cache/cache_format.hpp"
#include "effects/cache/cache_frame.hpp"
#include "effects/cache/vtk_cache.hpp"

namespace plume::cli {

// The file of `effect` at cached frame `frame`: "smoke.0012.ply" (the effect's name with
// any character but letters, digits, '-', '_' and '.' as '_').
[[nodiscard]] std::string cache_file_name(std::string_view effect, std::uint64_t frame, CacheFormat format);

class ParticleCacheWriter {
 public:
  // Creates `folder` if it is missing; throws OutputError when it cannot. Frames are
  // `steps_apart` steps apart, of the run `fingerprint` names (PLY files record both).
  ParticleCacheWriter(std::filesystem::path folder, CacheFormat format, std::uint64_t steps_apart,
                      std::uint64_t fingerprint);

  // Writes frame `frame` of every effect in `world`, as it is now. Throws OutputError.
  void write(const World& world, std::uint64_t frame);

  // For a run resumed from a checkpoint: frames [0, frames_before) were written by the runs
  // before it (frame f at time frame_times[f]); the .pvd indexes list those on disk, and
  // from now on a file already on disk (whole: it was renamed into place) is kept as it is,
  // not written again, as a deterministic run would write the same bytes.
  void resume(const World& world, std::span<const double> frame_times);

  // The file of `effect` at `frame`: "smoke.0012.ply".
  [[nodiscard]] std::string file_name(std::string_view effect, std::uint64_t frame) const;

 private:
  struct Index {
    std::string effect;
    std::vector<PvdEntry> entries;
  };

  void write_frame(const CacheFrame& frame, std::uint64_t number);
  void add_to_index(std::string_view effect, const std::string& file, double time);
  void write_index(const Index& index);

  std::filesystem::path folder_;
  CacheFormat format_;
  CacheFrame frame_;
  std::vector<Index> indexes_;  // VTK only: each effect's frames so far
  bool keep_existing_ = false;  // resumed: files on disk are whole frames of this run
};

}  // namespace plume::cli
