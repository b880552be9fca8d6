#pragma once
#include <stdexcept>

namespace plume::cli {

// The command line asks for something that cannot be done as asked: an unknown option, a
// malformed value. The program exits with status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume::cli
