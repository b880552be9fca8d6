#include "effects/cli/checkpoint_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "effects/checkpoint/checkpoint.hpp"
#include "effects/checkpoint/scene_fingerprint.hpp"
#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {

std::uint64_t run_fingerprint(std::string_view scene_text, const World& world, std::uint64_t seed) {
  return scene_fingerprint(scene_text, world.dt(), world.integrator(), seed);
}

void write_checkpoint(const std::string& path, const World& world, std::uint64_t fingerprint) {
  const std::vector<std::uint8_t> bytes = checkpoint_bytes(world, fingerprint);
  AtomicOutputFile file(path);
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.stream()) != bytes.size()) {
    throw OutputError("cannot write \"" + path + "\": " + std::strerror(errno));
  }
  file.commit();
}

}  // namespace plume::cli
