#pragma once
#include <stdexcept>

namespace plume {

// Bad scene input: the message names the file and, where there is one, the JSON path or
// the line and column, e.g. "rain.json: /effects/2/generate/count: expected a positive
// integer, got -5". A host reports it as the user's mistake, not as a failure of Plume.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume
