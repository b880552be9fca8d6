// libFuzzer target for the Butcher tableau loader of `plume accuracy --tableau`: any bytes
// must either give a tableau or a SceneError, never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <plume/scene_error.hpp>

#include "effects/scene/tableau_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)plume::parse_tableau(text, "fuzz.json");
  } catch (const plume::SceneError&) {
    // Rejected with a message: the loader did its job.
  }
  return 0;
}
