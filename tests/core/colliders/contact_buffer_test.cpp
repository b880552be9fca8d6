// A worker's impact buffer keeps the earliest `budget` impacts in pool order whatever order
// they arrive in, and counts every one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "core/colliders/contact_buffer.hpp"

namespace plume {
namespace {

TEST(ContactBuffer, KeepsTheEarliestBudgetInPoolOrderFromAnyArrivalOrder) {
  // 500 impacts: particles 0 ... 249 on colliders 0 and 1, shuffled.
  std::vector<ContactEvent> impacts;
  for (std::uint64_t p = 0; p < 250; ++p) {
    for (std::uint32_t c = 0; c < 2; ++c) impacts.push_back({p, c, 1.0f, Vec3f::Zero(), Vec3f::UnitY(), p});
  }
  std::mt19937 shuffle(7);
  std::shuffle(impacts.begin(), impacts.end(), shuffle);
  for (const std::size_t budget : {std::size_t{0}, std::size_t{1}, std::size_t{37}, std::size_t{500}, std::size_t{800}}) {
    ContactBuffer buffer;
    buffer.reserve(budget);
    for (const ContactEvent& e : impacts) buffer.record(e);
    EXPECT_EQ(buffer.seen(), 500u);
    buffer.sort();
    const std::size_t kept = std::min<std::size_t>(budget, 500);
    ASSERT_EQ(buffer.unmerged().size(), kept) << "budget " << budget;
    for (std::size_t k = 0; k < kept; ++k) {
      EXPECT_EQ(buffer.unmerged()[k].particle, k / 2);
      EXPECT_EQ(buffer.unmerged()[k].collider, k % 2);
    }
    buffer.clear();
    EXPECT_EQ(buffer.seen(), 0u);
    EXPECT_TRUE(buffer.unmerged().empty());
  }
}

}  // namespace
}  // namespace plume
