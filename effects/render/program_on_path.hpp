#pragma once
// Finding the external programs Plume drives (ffmpeg for videos, gnuplot for diagrams)
// before any work starts, so that a missing one is a clear error and not a failure halfway.
#include <string>

namespace plume {

// Whether `program` names an executable file in a folder of PATH (an empty entry is the
// current folder).
bool program_on_path(const std::string& program);

}  // namespace plume
