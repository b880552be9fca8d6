#pragma once
// How far a render has got: on a terminal a bar redrawn in place with the frame count,
// the rate and the time left; otherwise (a log, a pipe) a plain line at every tenth.
#include <cstdint>
#include <cstdio>

namespace plume::cli {

class RenderProgress {
 public:
  RenderProgress(std::FILE* out, std::uint64_t total, bool terminal);
  // A bar left drawn by a run that stops or fails gets its line ended, so the message that
  // follows on the terminal starts a line of its own.
  ~RenderProgress();
  RenderProgress(const RenderProgress&) = delete;
  RenderProgress& operator=(const RenderProgress&) = delete;

  // `done` frames of the total are rendered after `seconds` of wall time.
  void update(std::uint64_t done, double seconds);
  // Ends the bar's line (a terminal only).
  void finish();

 private:
  std::FILE* out_;
  std::uint64_t total_;
  bool terminal_;
  std::uint64_t next_tenth_ = 1;
  double last_drawn_ = -1.0;
  bool line_open_ = false;  // a bar is drawn and its line not ended
};

}  // namespace plume::cli
