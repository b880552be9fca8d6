// plume_consumer_clip SCENE STEPS OUT.png: steps a scene through the public API and draws its
// last frame with Plume::render's ClipRenderer, as a tool that makes clips does.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <utility>

#include <plume/clip_renderer.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: plume_consumer_clip SCENE STEPS OUT.png\n");
    return 2;
  }
  try {
    plume::World world(plume::load_scene(argv[1]), {.threads = 2});
    for (std::uint64_t i = 0, steps = std::stoull(argv[2]); i < steps; ++i) world.step();
    plume::ClipRenderer renderer(320, 180);
    renderer.draw(world);
    renderer.write_png(argv[3]);
    std::printf("%s: %dx%d, %zu particles\n", argv[3], renderer.width(), renderer.height(), world.alive());
    return 0;
  } catch (const std::exception& error) {  // plume::SceneError, plume::RenderError
    std::fprintf(stderr, "plume_consumer_clip: %s\n", error.what());
  }
  return 1;
}
