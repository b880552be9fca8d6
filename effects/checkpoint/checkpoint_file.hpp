#pragma once
// The checkpoint file: a 40-byte header, then the payload (the World's state, world_state.hpp).
// Every field little-endian:
//
//   offset  bytes  field
//        0      8  magic "PLUMECKP"
//        8      4  format version (kCheckpointVersion)
//       12      4  header bytes (40)
//       16      8  scene fingerprint (scene_fingerprint.hpp)
//       24      8  payload bytes
//       32      8  FNV-1a 64 of header bytes [0, 32) and then of the payload
//       40      -  payload
//
// The checksum covers the header too, so a damaged fingerprint or size reads as damage, not as
// another scene. A reader refuses a newer version before it trusts any other field.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace plume {

// 2: colliders' placements since the last step (World::move_collider) are kept.
// 3: each system's step count, which says when its tiles at rest are checked.
inline constexpr std::uint32_t kCheckpointVersion = 3;
inline constexpr std::size_t kCheckpointHeaderBytes = 40;

// The file's bytes: the header for `payload` and `fingerprint`, then the payload.
[[nodiscard]] std::vector<std::uint8_t> seal_checkpoint(std::span<const std::uint8_t> payload,
                                                        std::uint64_t fingerprint);

// The payload of the checkpoint `file` holds (`bytes`), once the header has said it is whole
// and of this scene. Throws CheckpointError naming `file` and what is wrong.
[[nodiscard]] std::span<const std::uint8_t> checked_payload(const std::filesystem::path& file,
                                                            std::span<const std::uint8_t> bytes,
                                                            std::uint64_t fingerprint);

// The bytes of `file`; throws CheckpointError when it cannot be read.
[[nodiscard]] std::vector<std::uint8_t> read_checkpoint_file(const std::filesystem::path& file);

}  // namespace plume
