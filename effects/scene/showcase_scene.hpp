#pragma once
// The showcase scene `plume render` draws when given no scene file: scenes/showcase.json,
// embedded in the program when it is built, so the program needs no files beside it.
#include <string_view>

#include <plume/scene.hpp>

namespace plume {

// The JSON text of scenes/showcase.json as it was at build time.
std::string_view showcase_scene_text();

// The showcase parsed; errors would name it "showcase".
Scene showcase_scene();

}  // namespace plume
