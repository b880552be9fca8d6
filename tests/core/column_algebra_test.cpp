#include "core/column_algebra.hpp"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

namespace plume {
namespace {

using State = ColumnState<float>;

State ramp(std::size_t n, float scale) {
  State s(n);
  for (std::size_t c = 0; c < State::kColumns; ++c) {
    for (std::size_t i = 0; i < n; ++i) s.column(c)[i] = scale * static_cast<float>(c * 1000 + i % 997);
  }
  return s;
}

TEST(ColumnState, ResizeWithinCapacityKeepsStorage) {
  State s(1000);
  const float* before = s.column(0);
  s.resize(10);
  EXPECT_EQ(s.size(), 10u);
  EXPECT_EQ(s.dimension(), 60u);
  s.resize(1000);
  EXPECT_EQ(s.column(0), before);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(s.column(5)) % 64, 0u);
}

TEST(ColumnAlgebra, CombineComputesTheLinearCombination) {
  const std::size_t n = 5000;
  State x = ramp(n, 1.0f), k1 = ramp(n, 0.5f), k2 = ramp(n, -0.25f), y(n);
  ColumnAlgebra<float, SerialExecutor>::combine<2>(y, x, {2.0, 4.0}, {&k1, &k2});
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 0; i < n; i += 37) {
      EXPECT_FLOAT_EQ(y.column(c)[i], x.column(c)[i] + 2.0f * k1.column(c)[i] + 4.0f * k2.column(c)[i]);
    }
  }
}

TEST(ColumnAlgebra, AddPartTouchesOnlyTheNamedHalf) {
  const std::size_t n = 100;
  State y = ramp(n, 1.0f), k = ramp(n, 1.0f);
  const State before = [&] {
    State copy(n);
    ColumnAlgebra<float, SerialExecutor>::copy(copy, y);
    return copy;
  }();
  ColumnAlgebra<float, SerialExecutor>::add_part(y, Part::position, 0.5, k, Part::velocity);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(y.column(c)[i], before.column(c)[i] + 0.5f * k.column(c + 3)[i]);
      EXPECT_EQ(y.column(c + 3)[i], before.column(c + 3)[i]);
    }
  }
}

TEST(ColumnAlgebra, ParallelAndSerialExecutorsAgreeBitForBit) {
  const std::size_t n = 100'003;  // not a multiple of any grain
  State x = ramp(n, 0.001f), k1 = ramp(n, 0.3f), k2 = ramp(n, 0.7f), k3 = ramp(n, -0.2f);
  State serial(n), parallel(n);
  ColumnAlgebra<float, SerialExecutor>::combine<3>(serial, x, {0.1, 0.2, 0.3}, {&k1, &k2, &k3});
  tbb::task_arena arena(4);
  arena.execute([&] {
    ColumnAlgebra<float, ParallelExecutor>::combine<3>(parallel, x, {0.1, 0.2, 0.3}, {&k1, &k2, &k3});
  });
  for (std::size_t c = 0; c < 6; ++c) {
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(serial.column(c)[i], parallel.column(c)[i]);
  }
}

}  // namespace
}  // namespace plume
