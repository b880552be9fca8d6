#include "effects/cli/staging_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {

StagingFolder::StagingFolder(std::filesystem::path folder) : folder_(std::move(folder)) {
  std::string name = (folder_ / ".plume-staging.XXXXXX").string();
  if (mkdtemp(name.data()) == nullptr) {
    throw OutputError("cannot write into folder \"" + folder_.string() + "\": " + std::strerror(errno));
  }
  staging_ = name;
}

StagingFolder::~StagingFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
}

void StagingFolder::publish(const std::string& name) const {
  const std::filesystem::path target = folder_ / name;
  if (std::rename(staged(name).c_str(), target.c_str()) != 0) {
    throw OutputError("cannot write \"" + target.string() + "\": " + std::strerror(errno));
  }
}

}  // namespace plume::cli
