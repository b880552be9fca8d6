#pragma once
#include <stdexcept>

namespace plume {

// The renderer or a clip writer could not do its work: no OpenGL context, a shader that
// does not compile, an encoder that is missing or stopped. The message says which.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume
