#include "effects/checkpoint/scene_fingerprint.hpp"

#include <array>
#include <bit>
#include <nlohmann/json.hpp>
#include <string>

#include "effects/checkpoint/checkpoint_error.hpp"
#include "effects/checkpoint/fnv1a.hpp"

namespace plume {

namespace {

// h carried on over the eight bytes of `bits`, least significant first.
std::uint64_t fnv1a_bits(std::uint64_t bits, std::uint64_t h) {
  std::array<std::uint8_t, 8> little_endian{};
  for (std::size_t i = 0; i < little_endian.size(); ++i) little_endian[i] = static_cast<std::uint8_t>(bits >> (8 * i));
  return fnv1a(little_endian, h);
}

}  // namespace

std::uint64_t scene_fingerprint(std::string_view scene_text, double dt, std::string_view integrator,
                                std::uint64_t seed) {
  nlohmann::json scene = nlohmann::json::parse(scene_text, nullptr, false, true);
  if (scene.is_discarded()) throw CheckpointError("the scene is not JSON: it has no checkpoint fingerprint");
  if (scene.is_object()) scene.erase("threads");
  std::uint64_t h = fnv1a(scene.dump());
  return fnv1a_bits(seed, fnv1a(integrator, fnv1a_bits(std::bit_cast<std::uint64_t>(dt), h)));
}

}  // namespace plume
