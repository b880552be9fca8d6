#pragma once
// Reads a whole input file (a scene, a tableau) into memory.
#include <filesystem>
#include <string>
#include <string_view>

namespace plume {

// The bytes of `path`. Throws SceneError "cannot read <what> file "<path>": <reason>" when it
// cannot be opened or read (a missing file, a directory, no permission).
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace plume
