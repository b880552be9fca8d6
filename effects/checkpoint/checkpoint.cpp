#include "effects/checkpoint/checkpoint.hpp"

#include <string>

#include "effects/checkpoint/checkpoint_access.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/checkpoint_file.hpp"
#include "effects/world/world_access.hpp"

namespace plume {

std::vector<std::uint8_t> checkpoint_bytes(const World& world, std::uint64_t fingerprint) {
  ByteWriter payload;
  CheckpointAccess::save(WorldAccess::impl(world), payload);
  return seal_checkpoint(payload.bytes(), fingerprint);
}

void restore_checkpoint(World& world, const std::filesystem::path& file, std::span<const std::uint8_t> bytes,
                        std::uint64_t fingerprint) {
  ByteReader payload(checked_payload(file, bytes, fingerprint));
  try {
    CheckpointAccess::restore(WorldAccess::impl(world), payload);
  } catch (const CheckpointError& error) {
    throw CheckpointError("checkpoint \"" + file.string() + "\": " + error.what());
  }
}

void restore_checkpoint(World& world, const std::filesystem::path& file, std::uint64_t fingerprint) {
  const std::vector<std::uint8_t> bytes = read_checkpoint_file(file);
  restore_checkpoint(world, file, bytes, fingerprint);
}

}  // namespace plume
