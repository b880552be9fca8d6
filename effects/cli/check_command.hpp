#pragma once
#include <cstdio>

#include "effects/cli/arguments.hpp"

namespace plume::cli {

// `plume check`: loads the scene (throwing SceneError as simulate would) and prints what
// it would simulate: the step, each effect with its window, layers, pool sizes and the
// parameter values it ends up with. Allocates no preset pool.
void check(const CheckOptions& options, std::FILE* out);

}  // namespace plume::cli
