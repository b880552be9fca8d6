// The algebras' run-time combinations and error norms, on Eigen vectors and on pool
// columns: the linear combination of any number of terms, and norms that see a NaN.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/column_algebra.hpp"
#include "core/eigen_algebra.hpp"

namespace plume {
namespace {

using Vector = Eigen::VectorXd;
using Columns = ColumnState<float>;

// Terms 1 to 11: through the unrolled combinations and past them.
class EigenCombineN : public ::testing::TestWithParam<int> {};

TEST_P(EigenCombineN, IsXPlusHTimesTheWeightedSum) {
  const int terms = GetParam();
  const Vector x = Vector::LinSpaced(5, -1.0, 1.0);
  std::vector<Vector> k;
  std::vector<const Vector*> pointers;
  std::vector<double> a;
  for (int j = 0; j < terms; ++j) {
    k.push_back(Vector::LinSpaced(5, 0.5 * j, 2.0 + j));
    a.push_back(0.25 * (j + 1) * (j % 2 == 0 ? 1 : -1));
  }
  for (const Vector& v : k) pointers.push_back(&v);
  Vector y(5);
  EigenAlgebra<double>::combine_n(y, x, 0.1, a, pointers);
  for (Eigen::Index i = 0; i < 5; ++i) {
    double sum = 0.0;
    for (int j = 0; j < terms; ++j) sum += a[j] * k[j][i];
    EXPECT_NEAR(y[i], x[i] + 0.1 * sum, 1e-15) << terms << " terms, entry " << i;
  }
  // In place: y may be x.
  Vector z = x;
  EigenAlgebra<double>::combine_n(z, z, 0.1, a, pointers);
  EXPECT_EQ(z, y);
}

INSTANTIATE_TEST_SUITE_P(Terms, EigenCombineN, ::testing::Range(1, 12));

Columns filled(std::size_t n, float scale) {
  Columns s(n);
  for (std::size_t c = 0; c < Columns::kColumns; ++c) {
    for (std::size_t i = 0; i < n; ++i) s.column(c)[i] = scale * static_cast<float>((c * 31 + i) % 101);
  }
  return s;
}

TEST(ColumnCombineN, IsXPlusHTimesTheWeightedSumAndTheSameOnAnyThreadCount) {
  const std::size_t n = 10'007;
  const Columns x = filled(n, 0.01f), k0 = filled(n, 0.3f), k1 = filled(n, -0.2f), k2 = filled(n, 0.05f);
  const std::vector<const Columns*> k = {&k0, &k1, &k2};
  const std::vector<double> a = {0.5, 0.25, -1.0};
  Columns serial(n), parallel(n);
  ColumnAlgebra<float, SerialExecutor>::combine_n(serial, x, 0.2, a, k);
  tbb::task_arena arena(4);
  arena.execute([&] { ColumnAlgebra<float, ParallelExecutor>::combine_n(parallel, x, 0.2, a, k); });
  for (std::size_t c = 0; c < Columns::kColumns; ++c) {
    for (std::size_t i = 0; i < n; ++i) {
      const float sum = 0.5f * k0.column(c)[i] + 0.25f * k1.column(c)[i] - 1.0f * k2.column(c)[i];
      ASSERT_FLOAT_EQ(serial.column(c)[i], x.column(c)[i] + 0.2f * sum);
      ASSERT_EQ(serial.column(c)[i], parallel.column(c)[i]);
    }
  }
}

TEST(ErrorNorms, AreTheLargestScaledEntryInBothAlgebras) {
  Vector y(3), z(3), x(3);
  x << 1.0, -10.0, 0.0;
  y << 1.0, -10.0, 0.5;
  z << 1.1, -10.2, 0.5;
  // |y - z| / (atol + rtol max(|x|, |y|)) with atol = rtol = 0.01: 0.1/0.02, 0.2/0.11, 0.
  EXPECT_NEAR(EigenAlgebra<double>::error_ratio(y, z, x, 0.01, 0.01), 5.0, 1e-12);
  // |y| / (atol + rtol |x|): 1/0.02, 10/0.11, 0.5/0.01.
  EXPECT_NEAR(EigenAlgebra<double>::scaled_norm(y, x, 0.01, 0.01), 10.0 / 0.11, 1e-12);

  const std::size_t n = 9000;
  Columns cy = filled(n, 1.0f), cz = filled(n, 1.0f), cx = filled(n, 1.0f);
  cz.column(4)[8123] += 0.5f;
  const double scale = 0.01 + 0.01 * std::abs(double(cy.column(4)[8123]));
  const double expected = 0.5 / scale;
  using Serial = ColumnAlgebra<float, SerialExecutor>;
  using Parallel = ColumnAlgebra<float, ParallelExecutor>;
  const double serial = Serial::error_ratio(cy, cz, cx, 0.01, 0.01);
  EXPECT_NEAR(serial, expected, 1e-3 * expected);
  tbb::task_arena arena(4);
  double parallel = 0.0;
  arena.execute([&] { parallel = Parallel::error_ratio(cy, cz, cx, 0.01, 0.01); });
  EXPECT_EQ(parallel, serial);
}

TEST(ErrorNorms, ANaNAnywhereMakesTheNormNaN) {
  Vector y = Vector::Ones(4), z = Vector::Ones(4), x = Vector::Ones(4);
  y[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(EigenAlgebra<double>::error_ratio(y, z, x, 1e-6, 1e-6)));
  y[0] = 1.0;
  y[3] = std::numeric_limits<double>::quiet_NaN();  // after larger entries
  EXPECT_TRUE(std::isnan(EigenAlgebra<double>::error_ratio(y, z, x, 1e-6, 1e-6)));
  EXPECT_TRUE(std::isnan(EigenAlgebra<double>::scaled_norm(y, x, 1e-6, 1e-6)));

  const std::size_t n = 20'000;
  Columns cy = filled(n, 1.0f), cz = filled(n, 1.0f), cx = filled(n, 1.0f);
  cy.column(2)[19'999] = std::numeric_limits<float>::quiet_NaN();
  using Serial = ColumnAlgebra<float, SerialExecutor>;
  using Parallel = ColumnAlgebra<float, ParallelExecutor>;
  EXPECT_TRUE(std::isnan(Serial::error_ratio(cy, cz, cx, 1e-6, 1e-6)));
  tbb::task_arena arena(4);
  double parallel = 0.0;
  arena.execute([&] { parallel = Parallel::error_ratio(cy, cz, cx, 1e-6, 1e-6); });
  EXPECT_TRUE(std::isnan(parallel));
}

// The embedded pair's error measured from the stages, h sum_j (b_j - b_hat_j) k_j, is the
// error of the embedded solution formed and compared (to rounding), for every stage count
// the unrolled path covers and for a longer row, and NaN in a stage makes it NaN.
TEST(ErrorNorms, TheEmbeddedErrorFromTheStagesIsTheFormedSolutionsError) {
  using A = EigenAlgebra<double>;
  for (std::size_t stages : {1u, 2u, 7u, 8u, 11u}) {
    std::vector<Vector> k;
    std::vector<const Vector*> kp;
    std::vector<double> b, b_hat;
    for (std::size_t j = 0; j < stages; ++j) {
      Vector kj(5);
      for (Eigen::Index i = 0; i < 5; ++i) kj[i] = std::sin(1.0 + 0.7 * double(j) + 1.3 * double(i));
      k.push_back(kj);
      b.push_back(1.0 / double(stages) + 0.01 * double(j));
      b_hat.push_back(1.0 / double(stages) - 0.02 * std::cos(double(j)));
    }
    for (const Vector& kj : k) kp.push_back(&kj);
    Vector x(5), y(5), z(5);
    x << 1.0, -2.0, 0.5, 0.0, 3.0;
    const double h = 0.1;
    A::combine_n(y, x, h, b, kp);
    A::combine_n(z, x, h, b_hat, kp);
    const double formed = A::error_ratio(y, z, x, 1e-6, 1e-6);
    EXPECT_NEAR(A::embedded_error_ratio(y, x, h, b, b_hat, kp, 1e-6, 1e-6), formed, 1e-9 * formed) << stages;
    k.back()[2] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(A::embedded_error_ratio(y, x, h, b, b_hat, kp, 1e-6, 1e-6))) << stages;
  }
}

}  // namespace
}  // namespace plume
