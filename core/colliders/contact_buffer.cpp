#include "core/colliders/contact_buffer.hpp"

#include <algorithm>

namespace plume {
namespace {

// std::*_heap keep the greatest element by this order on top: the latest kept impact.
constexpr auto kOrder = [](const ContactEvent& a, const ContactEvent& b) { return comes_before(a, b); };

}  // namespace

void ContactBuffer::reserve(std::size_t budget) {
  budget_ = budget;
  kept_.clear();
  kept_.reserve(budget);
  seen_ = 0;
  merged_ = 0;
}

void ContactBuffer::record(const ContactEvent& event) noexcept {
  ++seen_;
  if (kept_.size() < budget_) {
    kept_.push_back(event);
    if (kept_.size() == budget_) std::make_heap(kept_.begin(), kept_.end(), kOrder);
    return;
  }
  if (budget_ == 0 || !comes_before(event, kept_.front())) return;
  std::pop_heap(kept_.begin(), kept_.end(), kOrder);
  kept_.back() = event;
  std::push_heap(kept_.begin(), kept_.end(), kOrder);
}

void ContactBuffer::sort() noexcept {
  std::sort(kept_.begin(), kept_.end(), kOrder);
  merged_ = 0;
}

void ContactBuffer::clear() noexcept {
  kept_.clear();
  seen_ = 0;
  merged_ = 0;
}

}  // namespace plume
