#pragma once
// A particle cache that cannot be read back: missing, truncated, corrupt, or written by a
// run of another scene (or step, integrator, seed) or at other frame times. The message
// names the file and what is wrong with it; the program reports it as bad input (status 2).
#include <stdexcept>

namespace plume {

class CacheError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume
