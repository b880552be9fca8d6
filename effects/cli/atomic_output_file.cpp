#include "effects/cli/atomic_output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

namespace plume::cli {
namespace {

// The permissions a plain fopen() would have given: mkstemp() creates files 0600.
mode_t default_file_mode() {
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

// Built by appending: "." + std::string trips a false -Wrestrict in GCC 12.
std::string temporary_prefix(const std::filesystem::path& target) {
  std::string prefix = ".";
  prefix += target.filename().string();
  prefix += ".plume-";
  return prefix;
}

}  // namespace

AtomicOutputFile::AtomicOutputFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) {
    errno = EISDIR;
    fail();
  }
  // Hidden, next to the target, named for its owner: ".x.csv.plume-host-12.Ab12Cd".
  temporary_ = (target_.parent_path() / (temporary_prefix(target_) + owner_tag() + ".XXXXXX")).string();
  const int fd = mkostemp(temporary_.data(), O_CLOEXEC);
  if (fd < 0) {
    temporary_.clear();
    fail();
  }
  // Held until this object goes, so a later run takes the file for work in progress.
  if (!lock_.lock(fd)) {
    const int error = errno;
    close(fd);
    std::remove(temporary_.c_str());
    temporary_.clear();
    errno = error;
    fail();
  }
  fchmod(fd, default_file_mode());
  stream_ = fdopen(fd, "w");
  if (stream_ == nullptr) {
    const int error = errno;
    close(fd);
    std::remove(temporary_.c_str());
    temporary_.clear();
    errno = error;
    fail();
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  if (stream_ != nullptr) std::fclose(stream_);
  if (!temporary_.empty()) std::remove(temporary_.c_str());
}

void AtomicOutputFile::commit() {
  const bool written = std::fflush(stream_) == 0 && std::ferror(stream_) == 0;
  const int write_error = errno;
  const bool closed = std::fclose(stream_) == 0;
  stream_ = nullptr;
  if (!written) {
    errno = write_error;
    fail();
  }
  if (!closed || std::rename(temporary_.c_str(), target_.c_str()) != 0) fail();
  committed_ = true;
}

void AtomicOutputFile::remove_abandoned_temporaries(const std::filesystem::path& target) {
  if (target.filename().empty()) return;
  std::string what = "\"";
  what += target.string();
  what += '"';
  remove_abandoned(target.parent_path(), temporary_prefix(target), what);
}

void AtomicOutputFile::fail() const {
  throw OutputError("cannot write \"" + target_.string() + "\": " + std::strerror(errno));
}

}  // namespace plume::cli
