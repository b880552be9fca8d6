#pragma once
#include <cstdio>

#include "effects/cli/arguments.hpp"

namespace plume::cli {

// `plume simulate`: loads the scene, applies the options, steps the world and reports on
// stdout. Throws SceneError for bad input, OutputError when the dump cannot be written (or
// another run is writing it), and StopRequested between steps once a stop signal came.
void simulate(const SimulateOptions& options, std::FILE* out);

}  // namespace plume::cli
