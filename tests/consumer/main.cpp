// plume_consumer SCENE STEPS [THREADS]: steps a scene through the public API alone
// (<plume/world.hpp>, Plume::engine) and prints the World's state hash as
// `plume simulate SCENE --steps STEPS --hash` does, so that CI can compare the two.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include <plume/world.hpp>

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: plume_consumer SCENE STEPS [THREADS]\n");
    return 2;
  }
  try {
    const std::uint64_t steps = std::stoull(argv[2]);
    const int threads = argc == 4 ? std::stoi(argv[3]) : 0;
    plume::Scene scene = plume::load_scene(argv[1]);
    plume::World world(std::move(scene), {.threads = threads});
    for (std::uint64_t i = 0; i < steps; ++i) world.step();
    std::printf("state-hash: %s\n", world.state_hash().c_str());
    return 0;
  } catch (const std::exception& error) {  // plume::SceneError for a bad scene
    std::fprintf(stderr, "plume_consumer: %s\n", error.what());
  }
  return 1;
}
