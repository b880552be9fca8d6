#pragma once
#include <cstdio>

namespace plume::cli {

// `plume effects`: every preset a scene can name, with each parameter's default and meaning.
void list_effects(std::FILE* out);

}  // namespace plume::cli
