#pragma once
// A particle system's impacts on its colliders over one step: each worker records into a
// buffer of its own (core/colliders/contact_buffer.hpp) inside the chunked collision pass,
// and after it gather() merges them serially into the step's first `budget` impacts in pool
// order, counting those past the budget as dropped. The result is the same at any thread
// count, and after each worker's first step nothing allocates.
#include <tbb/enumerable_thread_specific.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/colliders/contact_buffer.hpp"

namespace plume {

class ContactLog {
 public:
  explicit ContactLog(std::size_t budget, ContactReaction reaction);

  [[nodiscard]] std::size_t budget() const noexcept { return budget_; }
  [[nodiscard]] const ContactReaction& reaction() const noexcept { return reaction_; }
  // The calling worker's buffer, for the collision pass (sized on a worker's first call).
  [[nodiscard]] ContactBuffer& local();
  // After the pass, serially: merges the workers' buffers into events() and empties them.
  void gather() noexcept;
  // Forgets the last step's impacts.
  void clear() noexcept;

  [[nodiscard]] std::span<const ContactEvent> events() const noexcept { return events_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  std::size_t budget_;
  ContactReaction reaction_;
  tbb::enumerable_thread_specific<ContactBuffer> per_thread_;
  std::vector<ContactEvent> events_;
  std::uint64_t dropped_ = 0;
};

}  // namespace plume
