#pragma once
// A clip could not be made: no off-screen OpenGL context, a shader that does not compile, a
// frame that cannot be written, an encoder that is missing or stopped. The message says which.
#include <stdexcept>

namespace plume {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume
