#pragma once
// The program's side of checkpoints (effects/checkpoint/): which scene and options a run's
// state belongs to, and writing a checkpoint whole under its name (AtomicOutputFile).
#include <cstdint>
#include <string>
#include <string_view>

#include <plume/world.hpp>

namespace plume::cli {

// The fingerprint of a run of the scene whose JSON is `scene_text`, as `world` steps it
// (its dt and integrator) from `seed` (scene_fingerprint.hpp).
[[nodiscard]] std::uint64_t run_fingerprint(std::string_view scene_text, const World& world, std::uint64_t seed);

// Writes the checkpoint of `world` to `path`; throws OutputError.
void write_checkpoint(const std::string& path, const World& world, std::uint64_t fingerprint);

}  // namespace plume::cli
