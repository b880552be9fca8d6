#pragma once
#include <cstdio>

#include "effects/cli/arguments.hpp"

namespace plume::cli {

// `plume simulate`: loads the scene, applies the options, steps the world and reports on
// stdout. Throws SceneError for bad input and OutputError when the dump cannot be written.
void simulate(const SimulateOptions& options, std::FILE* out);

}  // namespace plume::cli
