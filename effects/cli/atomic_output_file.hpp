#pragma once
// An output file that appears under its name only once it is complete: writes go to a
// temporary file in the same folder (so the final rename stays on one file system and is
// atomic), and commit() renames it into place. A run that fails or throws before commit()
// removes the temporary and leaves whatever was at the target untouched. The temporary
// names and locks its owner (run_owner.hpp), so one a killed run left can be told from one
// a running run is writing.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "effects/cli/run_owner.hpp"

namespace plume::cli {

// Output could not be written: "cannot write "out/x.csv": No such file or directory".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicOutputFile {
 public:
  // Creates the temporary file now, so a missing folder is reported before any work.
  explicit AtomicOutputFile(std::filesystem::path target);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  [[nodiscard]] std::FILE* stream() noexcept { return stream_; }
  // Where the content goes until commit(), for a program that writes the file itself.
  [[nodiscard]] const std::string& temporary_path() const noexcept { return temporary_; }
  // Flushes, closes and renames the temporary onto the target; throws OutputError.
  void commit();

  // Removes the temporaries of `target` that runs now gone left behind; throws OutputError
  // when another run is writing `target`. Called once per output before a run starts.
  static void remove_abandoned_temporaries(const std::filesystem::path& target);

 private:
  [[noreturn]] void fail() const;

  std::filesystem::path target_;
  std::string temporary_;
  OwnerLock lock_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

}  // namespace plume::cli
