#pragma once
// A clip's frames, made in a bounded pipeline: the caller simulates, draws and reads back
// each frame in order on its own thread (the GL context is current there and nowhere
// else), feeds whatever must see frames in order (the video, the contact sheet), and hands
// the frame to submit(); the slow per-frame work (compressing and writing the PNG) then
// runs as oneTBB tasks in a task arena of its own, on a copy of the frame in one of
// `in_flight` slots. When every slot is busy, submit() waits for the oldest one, so at most
// `in_flight` frames are held and the drawing stays at most that far ahead of the disk.
//
// A job's output depends on its frame alone, so the bytes written are the same at any
// thread count and any number of slots. A job that throws stops the clip: the exception
// comes out of the submit() or finish() that waits for its slot, and the destructor waits
// for every job still running, so nothing writes into a folder that is being cleaned up.
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "effects/render/image.hpp"

namespace plume {

class FramePipeline {
 public:
  using Job = std::function<void(const Image& frame)>;

  // `threads` run the jobs, the caller's counted (0: as many as the host has); `in_flight`
  // >= 1 frames are held.
  FramePipeline(int threads, std::size_t in_flight);
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Copies `frame` into a free slot and starts `job` on it; rethrows a failure of the job
  // that last held the slot.
  void submit(const Image& frame, Job job);
  // Waits for every job; rethrows the first failure in submission order.
  void finish();

  // Seconds the jobs took, summed over all of them (CPU time off the drawing thread).
  [[nodiscard]] double job_seconds() const noexcept;

 private:
  struct Slot;
  void wait(Slot& slot);

  struct Shared;
  std::unique_ptr<Shared> shared_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::size_t next_ = 0;  // the slot the next frame takes: the oldest
};

}  // namespace plume
