#include "effects/cli/run_owner.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <string_view>
#include <system_error>

#include "effects/cli/atomic_output_file.hpp"

namespace plume::cli {
namespace {

constexpr std::size_t kRandomPart = 6;  // mkstemp's and mkdtemp's XXXXXX

// "<tag>.XXXXXX" after the prefix, as owner_tag() and mkstemp() make it.
bool is_owned_name(std::string_view rest) {
  if (rest.size() < kRandomPart + 2 || rest[rest.size() - kRandomPart - 1] != '.') return false;
  const std::string_view random = rest.substr(rest.size() - kRandomPart);
  const std::string_view tag = rest.substr(0, rest.size() - kRandomPart - 1);
  const auto alphanumeric = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
  return std::all_of(random.begin(), random.end(), alphanumeric) && tag.find('-') != std::string_view::npos;
}

// "process 12 on host h" from the tag "h-12".
std::string describe_owner(std::string_view rest) {
  const std::string_view tag = rest.substr(0, rest.size() - kRandomPart - 1);
  const std::size_t dash = tag.rfind('-');
  return "process " + std::string(tag.substr(dash + 1)) + " on host " + std::string(tag.substr(0, dash));
}

}  // namespace

std::string owner_tag() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::string tag = host[0] != '\0' ? host : "localhost";
  for (char& c : tag) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_') c = '_';
  }
  return tag + "-" + std::to_string(getpid());
}

bool OwnerLock::lock(int fd) {
  fd_ = fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (fd_ < 0) return false;
  while (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    close(fd_);
    fd_ = -1;
    return false;
  }
  return true;
}

OwnerLock::~OwnerLock() {
  if (fd_ >= 0) close(fd_);
}

void remove_abandoned(const std::filesystem::path& folder, const std::string& prefix, const std::string& what) {
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder.empty() ? "." : folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string_view rest = std::string_view(name).substr(prefix.size());
    if (!is_owned_name(rest)) continue;
    const int fd = open(entry.path().c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
    if (fd < 0) continue;  // gone meanwhile, or not ours to judge
    OwnerLock lock;
    const bool abandoned = lock.lock(fd);
    close(fd);
    if (!abandoned) {
      throw OutputError(what + " is being written by another plume run (" + describe_owner(rest) +
                        "): two runs into one output are refused");
    }
    std::filesystem::remove_all(entry.path(), error);
  }
}

}  // namespace plume::cli
