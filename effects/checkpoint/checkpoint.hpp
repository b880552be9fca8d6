#pragma once
// Checkpoints of a World between steps: everything its next steps read, so that a World
// built from the same scene and restored steps on exactly as the saved one would have, to
// the bit and at any thread count. Internal: the plume program and Plume's tests use it
// (WorldAccess); the layout is in checkpoint_file.hpp and checkpoint_access.hpp.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <plume/world.hpp>

namespace plume {

// The checkpoint file's bytes for `world` as it is now, sealed with `fingerprint`
// (scene_fingerprint.hpp).
[[nodiscard]] std::vector<std::uint8_t> checkpoint_bytes(const World& world, std::uint64_t fingerprint);

// Restores `world`, freshly built from the scene with `fingerprint`, to the state the
// checkpoint `bytes` (read from `file`) holds. Throws CheckpointError naming `file`.
void restore_checkpoint(World& world, const std::filesystem::path& file, std::span<const std::uint8_t> bytes,
                        std::uint64_t fingerprint);
// The same, reading `file`.
void restore_checkpoint(World& world, const std::filesystem::path& file, std::uint64_t fingerprint);

}  // namespace plume
