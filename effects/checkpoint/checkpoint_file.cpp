#include "effects/checkpoint/checkpoint_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "effects/checkpoint/byte_stream.hpp"
#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/fnv1a.hpp"

namespace plume {
namespace {

constexpr char kMagic[8] = {'P', 'L', 'U', 'M', 'E', 'C', 'K', 'P'};
constexpr std::size_t kChecksumOffset = 32;

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

std::uint64_t checksum(std::span<const std::uint8_t> header, std::span<const std::uint8_t> payload) {
  return fnv1a(payload, fnv1a(header.first(kChecksumOffset)));
}

}  // namespace

std::vector<std::uint8_t> seal_checkpoint(std::span<const std::uint8_t> payload, std::uint64_t fingerprint) {
  ByteWriter header;
  for (const char c : kMagic) header.u8(static_cast<std::uint8_t>(c));
  header.u32(kCheckpointVersion);
  header.u32(static_cast<std::uint32_t>(kCheckpointHeaderBytes));
  header.u64(fingerprint);
  header.u64(payload.size());
  header.u64(checksum(header.bytes(), payload));
  std::vector<std::uint8_t> file = header.take();
  file.insert(file.end(), payload.begin(), payload.end());
  return file;
}

std::span<const std::uint8_t> checked_payload(const std::filesystem::path& file, std::span<const std::uint8_t> bytes,
                                              std::uint64_t fingerprint) {
  const auto refuse = [&](const std::string& what) {
    throw CheckpointError("checkpoint \"" + file.string() + "\": " + what);
  };
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    refuse("not a Plume checkpoint (no PLUMECKP header)");
  }
  if (bytes.size() < kCheckpointHeaderBytes) {
    refuse("truncated: " + std::to_string(bytes.size()) + " bytes, less than its " +
           std::to_string(kCheckpointHeaderBytes) + "-byte header");
  }
  ByteReader header(bytes.first(kCheckpointHeaderBytes).subspan(sizeof kMagic));
  const std::uint32_t version = header.u32();
  if (version > kCheckpointVersion) {
    refuse("format version " + std::to_string(version) + " is newer than this Plume reads (" +
           std::to_string(kCheckpointVersion) + "); resume it with the Plume that wrote it");
  }
  if (version == 0) refuse("format version 0 is not one Plume writes (damaged)");
  if (version < kCheckpointVersion) {
    refuse("format version " + std::to_string(version) + " is older than this Plume reads (" +
           std::to_string(kCheckpointVersion) + "); resume it with the Plume that wrote it");
  }
  const std::uint32_t header_bytes = header.u32();
  const std::uint64_t file_fingerprint = header.u64();
  const std::uint64_t payload_bytes = header.u64();
  const std::uint64_t sum = header.u64();
  if (header_bytes != kCheckpointHeaderBytes) refuse("damaged: header of " + std::to_string(header_bytes) + " bytes");
  const std::span<const std::uint8_t> payload = bytes.subspan(kCheckpointHeaderBytes);
  if (payload.size() != payload_bytes) {
    refuse((payload.size() < payload_bytes ? "truncated: " : "damaged: ") + std::to_string(payload.size()) +
           " bytes of state where its header says " + std::to_string(payload_bytes));
  }
  if (checksum(bytes, payload) != sum) {
    refuse("damaged: its checksum is " + hex(checksum(bytes, payload)) + " where its header says " + hex(sum));
  }
  if (file_fingerprint != fingerprint) {
    refuse("written for another scene or other options (fingerprint " + hex(file_fingerprint) + ", this run's " +
           hex(fingerprint) + "): resume with the scene, --dt and --integrator that wrote it");
  }
  return payload;
}

std::vector<std::uint8_t> read_checkpoint_file(const std::filesystem::path& file) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw CheckpointError("cannot read checkpoint \"" + file.string() + "\": " + std::strerror(errno));
  std::vector<std::uint8_t> bytes;
  std::uint8_t block[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(block, 1, sizeof block, in.get())) > 0) bytes.insert(bytes.end(), block, block + n);
  if (std::ferror(in.get())) {
    throw CheckpointError("cannot read checkpoint \"" + file.string() + "\": " + std::strerror(errno));
  }
  return bytes;
}

}  // namespace plume
