// libFuzzer target for the scene loader: any bytes must either give a SceneData or a SceneError,
// never a crash, a hang, undefined behaviour or an unbounded allocation.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <plume/scene_error.hpp>

#include "effects/scene/scene_data.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)plume::parse_scene_data(text, "fuzz.json");
  } catch (const plume::SceneError&) {
    // Rejected with a message: the loader did its job.
  }
  return 0;
}
