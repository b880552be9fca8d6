#include "effects/cli/staging_folder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {

namespace {

constexpr const char* kPrefix = ".plume-staging.";

}  // namespace

StagingFolder::StagingFolder(std::filesystem::path folder) : folder_(std::move(folder)) {
  remove_abandoned(folder_, kPrefix, "folder \"" + folder_.string() + "\"");
  std::string name = (folder_ / (kPrefix + owner_tag() + ".XXXXXX")).string();
  if (mkdtemp(name.data()) == nullptr) fail_to_write();
  staging_ = name;
  const int fd = open(name.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const bool locked = fd >= 0 && lock_.lock(fd);
  const int error = errno;
  if (fd >= 0) close(fd);
  if (!locked) {
    rmdir(name.c_str());
    errno = error;
    fail_to_write();
  }
}

void StagingFolder::fail_to_write() const {
  throw OutputError("cannot write into folder \"" + folder_.string() + "\": " + std::strerror(errno));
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
