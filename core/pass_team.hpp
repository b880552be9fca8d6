#pragma once
// A team of the arena's threads held for a run of many short parallel passes, where a
// tbb::parallel_for per pass would cost more in forking and joining than the pass's work.
// The implicit spring step's solve is such a run: a conjugate-gradient iteration makes about
// thirty passes of 1-30 us over a cloth's rows, and on two cores a parallel_for over 16
// blocks of 3.4 us of work in all took 5.4-5.8 us, longer than the work alone.
//
// As in Box2D v3's solver stages, the helpers spin between passes instead of going back to
// the scheduler. Each thread has a slot: a pass gives each slot a fixed share of its blocks,
// the same rows every pass, so a thread's rows stay in its own cache, and a thread claims
// its own blocks from its own slot (no shared counter to fight over). A thread that runs out
// takes blocks from the back of the other slots. The thread that runs the sequence (the leader) works on
// every pass and never waits for a helper that has not joined: a team whose helpers never
// start (one thread, or all of them busy elsewhere) finishes alone.
//
// A pass is split into fixed blocks of `block` items, whoever runs them: each block writes its
// own outputs (a reduction, sum(), writes one partial sum per block and adds them in block
// order after the pass), so results do not depend on the thread count. The functions a pass runs must not
// throw, and a body must run its parallel work as passes: a tbb::parallel_for inside it would
// find the helpers spinning and run on the leader alone.
//
// Synchronisation: a slot's word holds the pass's generation and the bounds of the slot's
// unclaimed blocks, [next, end), moved by compare-and-swap, so a claim is checked against
// the generation and the share it was made in. The pass's function is written into the slot
// before the word is published (release) and read only by a thread that has claimed a block
// through that word (acquire). A helper reports the blocks it ran in a generation when it
// has no more (release); the leader adds the reports of the pass's generation (acquire) and
// replaces the function only once every block is done.
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <thread>

namespace plume {

class PassTeam {
 public:
  // The most threads a team holds; an arena with more lends the team this many.
  static constexpr std::size_t kMaxThreads = 16;

  // Runs body(team) on the calling thread, with the arena's other threads (if free, and at
  // most `threads` in all) joining each pass the body makes. A helper is a worker lent to the
  // team for the whole run, so a run whose passes are too small to split asks for one thread.
  template <class Body>
  static void run(Body&& body, std::size_t threads = kMaxThreads) {
    PassTeam team;
    team.size_ = std::clamp<std::size_t>(static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()), 1,
                                         std::clamp<std::size_t>(threads, 1, kMaxThreads));
    if (team.size_ == 1) {
      body(team);
      return;
    }
    tbb::task_group group;
    for (std::size_t h = 1; h < team.size_; ++h) group.run([&team, h] { team.help(h); });
    const auto stop = [&] {
      team.stop_.store(true, std::memory_order_release);
      group.wait();
    };
    try {
      body(team);
    } catch (...) {
      stop();
      throw;
    }
    stop();
  }

  // Runs fn(begin, end) -> double as pass() does, keeps each block's value in partial (one
  // a block), and returns their sum added in block order: the same bits at any thread count.
  template <class Fn>
  double sum(std::size_t n, std::size_t block, std::span<double> partial, Fn&& fn) {
    pass(n, block, [&](std::size_t begin, std::size_t end) { partial[begin / block] = fn(begin, end); });
    double total = 0.0;
    for (std::size_t k = 0; k * block < n; ++k) total += partial[k];
    return total;
  }

  // Runs fn(begin, end) over [0, n) in blocks of `block` items and returns when every block
  // is done.
  template <class Fn>
  void pass(std::size_t n, std::size_t block, Fn&& fn) {
    if (n == 0) return;
    const std::size_t blocks = (n + block - 1) / block;
    std::size_t first = 0;  // the first block of the part published now
    const auto run_block = [&](std::size_t k) {
      const std::size_t begin = (first + k) * block;
      fn(begin, std::min(n, begin + block));
    };
    const Invoke invoke = [](const void* job, std::size_t k) { (*static_cast<decltype(&run_block)>(job))(k); };
    if (blocks == 1 || size_ == 1) {
      for (std::size_t k = 0; k < blocks; ++k) invoke(&run_block, k);
      return;
    }
    // A slot's word counts at most kMaxBlocks blocks: a longer pass is published in parts.
    for (; first < blocks; first += kMaxBlocks) {
      const std::size_t count = std::min(kMaxBlocks, blocks - first);
      ++generation_;
      for (std::size_t s = 0; s < size_; ++s) {
        slots_[s].job = &run_block;
        slots_[s].invoke = invoke;
        slots_[s].claim.store(pack(generation_, count * (s + 1) / size_, count * s / size_), std::memory_order_release);
      }
      // Every block is claimed once the leader's work returns: what is left is to wait for
      // the helpers' reports of the blocks they claimed.
      const std::size_t mine = work(0, generation_);
      for (std::uint32_t spins = 0; mine + reported() < count;) pause(spins);
    }
  }

 private:
  using Invoke = void (*)(const void*, std::size_t);
  static constexpr std::size_t kMaxBlocks = 0xffff;  // blocks a slot's word can count

  struct alignas(64) Slot {
    std::atomic<std::uint64_t> claim{0};  // generation << 32 | end << 16 | next: [next, end) unclaimed
    // The pass, for the thread that claims a block here: the same in every slot, kept in the
    // claim's cache line so that a claim brings the pass with it.
    const void* job = nullptr;
    Invoke invoke = nullptr;
  };
  struct alignas(64) Report {
    std::atomic<std::uint64_t> word{0};  // generation << 32 | blocks run in it
  };

  PassTeam() = default;

  static std::uint64_t pack(std::uint64_t generation, std::size_t end, std::size_t next) noexcept {
    return generation << 32 | std::uint64_t{end} << 16 | next;
  }

  // Runs the blocks left in the generation, this thread's slot first, and returns how many
  // it ran.
  std::size_t work(std::size_t me, std::uint32_t generation) noexcept {
    std::size_t ran = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      Slot& slot = slots_[(me + i) % size_];
      std::uint64_t word = slot.claim.load(std::memory_order_acquire);
      // A thread takes its own blocks from the front and another's from the back, so the
      // two meet only at the last block and a taken block is one its owner would reach last.
      const bool own = i == 0;
      for (;;) {
        const std::uint64_t next = word & 0xffffu, end = (word >> 16) & 0xffffu;
        if (word >> 32 != generation || next >= end) break;
        const std::uint64_t claimed = own ? word + 1 : word - (std::uint64_t{1} << 16);
        if (slot.claim.compare_exchange_weak(word, claimed, std::memory_order_acq_rel, std::memory_order_acquire)) {
          slot.invoke(slot.job, static_cast<std::size_t>(own ? next : end - 1));
          ++ran;
          word = slot.claim.load(std::memory_order_acquire);
        }
      }
    }
    return ran;
  }

  // The blocks the helpers report run in the leader's current pass.
  std::size_t reported() const noexcept {
    std::size_t sum = 0;
    for (std::size_t s = 1; s < size_; ++s) {
      const std::uint64_t report = reports_[s].word.load(std::memory_order_acquire);
      if (report >> 32 == generation_) sum += report & 0xffffffffu;
    }
    return sum;
  }

  // A helper: works on each pass as its slot is published, until the team stops.
  void help(std::size_t me) noexcept {
    std::uint32_t seen = 0;  // the generation this helper last worked on
    for (;;) {
      std::uint64_t word = slots_[me].claim.load(std::memory_order_acquire);
      for (std::uint32_t spins = 0; static_cast<std::uint32_t>(word >> 32) == seen; pause(spins)) {
        if (stop_.load(std::memory_order_acquire)) return;
        word = slots_[me].claim.load(std::memory_order_acquire);
      }
      seen = static_cast<std::uint32_t>(word >> 32);
      const std::size_t ran = work(me, seen);
      reports_[me].word.store(std::uint64_t{seen} << 32 | ran, std::memory_order_release);
    }
  }

  // A short wait between polls; in a long wait, the core goes to other threads now and then.
  static void pause(std::uint32_t& spins) noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if (++spins % 1024 == 0) std::this_thread::yield();
  }

  std::array<Slot, kMaxThreads> slots_{};
  std::array<Report, kMaxThreads> reports_{};
  std::atomic<bool> stop_{false};
  std::size_t size_ = 1;          // threads in the team, the leader's slot 0 among them
  std::uint32_t generation_ = 0;  // the leader's current pass
};

}  // namespace plume
