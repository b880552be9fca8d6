#pragma once
// A hidden folder inside an output folder where a run writes a set of files (a clip's
// frames) before any of them appears under its final name: publish() moves them all into
// the output folder once the whole set is complete. A run that fails or throws before
// publish() removes the folder with everything in it, so no partial set is left behind and
// files already under those names stay as they were. Creating it up front also proves the
// output folder writable before any work.
//
// The folder is named for its owner and locked while it runs (run_owner.hpp): staging
// folders that killed runs left in the output folder are removed first, and a folder
// another run is staging into is refused.
#include <filesystem>
#include <string>

#include "effects/cli/run_owner.hpp"

namespace plume::cli {

class StagingFolder {
 public:
  // Removes abandoned staging folders in `folder`, then creates
  // "<folder>/.plume-staging.<host>-<pid>.XXXXXX"; throws OutputError naming `folder` when
  // it cannot (no permission, a read-only file system, another run staging there).
  explicit StagingFolder(std::filesystem::path folder);
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  // Where the file that will be `<folder>/<name>` is written until publish().
  [[nodiscard]] std::filesystem::path staged(const std::string& name) const { return staging_ / name; }
  // Renames the staged file `name` onto `<folder>/<name>`; throws OutputError.
  void publish(const std::string& name) const;

 private:
  [[noreturn]] void fail_to_write() const;

  std::filesystem::path folder_;
  std::filesystem::path staging_;
  OwnerLock lock_;
};

}  // namespace plume::cli
