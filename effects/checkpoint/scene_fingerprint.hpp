#pragma once
// What a checkpoint is of: a hash (FNV-1a 64) of the scene file's canonical JSON (parsed and
// printed back with sorted keys and no spaces, so layout and key order do not matter; its
// "threads" left out, as the state does not depend on them), then of the step size's bits
// and the integrator's name as the run uses them (--dt and --integrator included), and of
// the seed's (a --seed given to plume render included).
#include <cstdint>
#include <string_view>

namespace plume {

// `scene_text` is the scene file's content; throws CheckpointError when it is not JSON.
[[nodiscard]] std::uint64_t scene_fingerprint(std::string_view scene_text, double dt, std::string_view integrator,
                                              std::uint64_t seed);

}  // namespace plume
