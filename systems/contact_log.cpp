#include "systems/contact_log.hpp"

namespace plume {

ContactLog::ContactLog(std::size_t budget, ContactReaction reaction) : budget_(budget), reaction_(reaction) {
  events_.reserve(budget);
}

ContactBuffer& ContactLog::local() {
  bool existed = false;
  ContactBuffer& buffer = per_thread_.local(existed);
  if (!existed) buffer.reserve(budget_);
  return buffer;
}

void ContactLog::gather() noexcept {
  events_.clear();
  std::uint64_t seen = 0;
  for (ContactBuffer& buffer : per_thread_) {
    seen += buffer.seen();
    buffer.sort();
  }
  // A k-way merge of the sorted buffers, k the workers: the earliest unmerged one each time.
  while (events_.size() < budget_) {
    ContactBuffer* earliest = nullptr;
    for (ContactBuffer& buffer : per_thread_) {
      if (buffer.unmerged().empty()) continue;
      if (earliest == nullptr || comes_before(buffer.unmerged().front(), earliest->unmerged().front())) earliest = &buffer;
    }
    if (earliest == nullptr) break;
    events_.push_back(earliest->unmerged().front());
    earliest->take();
  }
  dropped_ = seen - events_.size();
  for (ContactBuffer& buffer : per_thread_) buffer.clear();
}

void ContactLog::clear() noexcept {
  events_.clear();
  dropped_ = 0;
}

}  // namespace plume
