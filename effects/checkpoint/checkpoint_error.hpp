#pragma once
#include <stdexcept>

namespace plume {

// A checkpoint that cannot be resumed: not one, truncated, corrupt, of a newer format or of
// another scene. The message names the file and what is wrong with it; the program reports
// it as bad input (status 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume
