#pragma once
// Who owns a run's staging folder or temporary file, so that a later run can tell debris
// from work in progress. The name says who made it ("<prefix><host>-<pid>.XXXXXX"), for
// people and messages; a flock() held by the owner for as long as it runs says whether it
// still does: the kernel drops the lock when the owner exits, however it exits (SIGKILL
// included), and process ids reused since make no difference.
#include <filesystem>
#include <string>

namespace plume::cli {

// "<host>-<pid>" of this process, host name characters other than [A-Za-z0-9._] as '_'.
[[nodiscard]] std::string owner_tag();

// Holds an exclusive flock() on an open file or folder until destroyed.
class OwnerLock {
 public:
  OwnerLock() = default;
  // Locks the file or folder open as `fd` (the lock keeps a descriptor of its own);
  // returns false when another process holds it.
  [[nodiscard]] bool lock(int fd);
  ~OwnerLock();
  OwnerLock(const OwnerLock&) = delete;
  OwnerLock& operator=(const OwnerLock&) = delete;

 private:
  int fd_ = -1;
};

// Removes the entries of `folder` named "<prefix><tag>.XXXXXX" whose owner is gone, and
// throws OutputError when one's owner is still running: "<what> is being written by
// another plume run (process 12 on host h)", so two runs never share outputs.
void remove_abandoned(const std::filesystem::path& folder, const std::string& prefix, const std::string& what);

}  // namespace plume::cli
