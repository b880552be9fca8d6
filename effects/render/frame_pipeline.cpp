#include "effects/render/frame_pipeline.hpp"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>

namespace plume {

// `threads` in all, the caller's among them: the workers run the jobs while the caller
// draws the next frame, and the caller joins them when it waits for a slot (with one
// thread, that is where every job runs).
struct FramePipeline::Shared {
  explicit Shared(int threads) : arena(threads == 0 ? tbb::task_arena::automatic : threads, 1) {}
  tbb::task_arena arena;
  std::atomic<std::int64_t> job_nanoseconds{0};
};

struct FramePipeline::Slot {
  Image frame;
  tbb::task_group group;
  bool busy = false;
};

FramePipeline::FramePipeline(int threads, std::size_t in_flight) : shared_(std::make_unique<Shared>(threads)) {
  if (in_flight == 0) throw std::invalid_argument("a frame pipeline holds at least one frame");
  for (std::size_t i = 0; i < in_flight; ++i) slots_.push_back(std::make_unique<Slot>());
}

FramePipeline::~FramePipeline() {
  for (const std::unique_ptr<Slot>& slot : slots_) {
    if (!slot->busy) continue;
    try {
      wait(*slot);
    } catch (...) {  // already failing: the first error is the one reported
    }
  }
}

void FramePipeline::wait(Slot& slot) {
  if (!slot.busy) return;
  slot.busy = false;
  shared_->arena.execute([&] { slot.group.wait(); });  // rethrows the job's exception
}

void FramePipeline::submit(const Image& frame, Job job) {
  Slot& slot = *slots_[next_];
  next_ = (next_ + 1) % slots_.size();
  wait(slot);
  slot.frame = frame;  // same size every frame: no allocation after the first lap
  slot.busy = true;
  Shared* shared = shared_.get();
  shared_->arena.execute([&] {
    slot.group.run([&slot, shared, job = std::move(job)] {
      const auto start = std::chrono::steady_clock::now();
      job(slot.frame);
      const auto took = std::chrono::steady_clock::now() - start;
      shared->job_nanoseconds += std::chrono::duration_cast<std::chrono::nanoseconds>(took).count();
    });
  });
}

void FramePipeline::finish() {
  // Oldest first, so the failure reported is the earliest frame's.
  for (std::size_t i = 0; i < slots_.size(); ++i) wait(*slots_[(next_ + i) % slots_.size()]);
}

double FramePipeline::job_seconds() const noexcept {
  return 1e-9 * static_cast<double>(shared_->job_nanoseconds.load());
}

}  // namespace plume
