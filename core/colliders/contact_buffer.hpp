#pragma once
// One worker's impacts of a step, at most `budget` of them: those that come first in pool
// order (comes_before) among the ones it saw.
//
// Why this keeps exactly the step's first `budget` impacts in pool order, at any thread count:
// an impact among the step's first `budget` has fewer than `budget` impacts before it in the
// whole pool, so fewer in any one worker's share, and its worker keeps it. Merging the workers'
// kept impacts in order and taking the first `budget` then gives the same events for any
// split of the chunks among workers. Memory is workers x budget, not chunks x budget.
// Until the buffer is full an impact is appended; from then on the kept ones are a max-heap
// on the order, and an impact earlier than the latest kept replaces it. Nothing allocates
// after reserve().
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/colliders/contact_event.hpp"

namespace plume {

class ContactBuffer {
 public:
  // Room for `budget` impacts, allocated here, once.
  void reserve(std::size_t budget);
  [[nodiscard]] std::size_t budget() const noexcept { return budget_; }

  void record(const ContactEvent& event) noexcept;
  // After the step, for a merge: sorts the kept impacts into pool order (in place, without
  // allocating); then unmerged() are those not yet taken, take() takes the first of them.
  void sort() noexcept;
  [[nodiscard]] std::span<const ContactEvent> unmerged() const noexcept {
    return std::span<const ContactEvent>(kept_).subspan(merged_);
  }
  void take() noexcept { ++merged_; }
  // Every impact recorded since clear(), kept or not.
  [[nodiscard]] std::uint64_t seen() const noexcept { return seen_; }
  void clear() noexcept;

 private:
  std::vector<ContactEvent> kept_;
  std::size_t budget_ = 0;
  std::uint64_t seen_ = 0;
  std::size_t merged_ = 0;
};

}  // namespace plume
