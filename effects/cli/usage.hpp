#pragma once
#include <string>

namespace plume::cli {

// What `plume --help` prints.
std::string usage_text();
// What `plume --version` prints: "plume 0.1.0".
std::string version_text();

}  // namespace plume::cli
