#pragma once
// Implicit (backward) Euler for systems whose state is an Eigen vector of doubles, as on the
// lecture's slides: the step solves
//   x1 = x0 + h f(x1, t + h)
// for x1 by Newton's method on G(x) = x - x0 - h f(x, t + h), whose derivative is
// G'(x) = I - h J(x) with J = df/dx:
//   x <- x - (I - h J)^{-1} G(x),   starting from x = x0.
// On x' = -kx a step multiplies x by 1 / (1 + hk): it decays for every h > 0, which is why
// stiff systems take it; it also damps what it should not (a circle spirals inwards).
//
// The Newton matrix is factorised once, at x0, and kept while the iteration contracts
// quickly (for a linear system the first iteration is exact and the second confirms it);
// when an update is more than kRefreshContraction of the one before, J is taken afresh at
// the current iterate (full Newton). J comes from the system's
// jacobian(Eigen::MatrixXd&) or jacobian(Eigen::SparseMatrix<double>&) where it has one,
// else from forward differences, one derivative evaluation per unknown. The solve is dense
// (PartialPivLU) for a dense J and for difference Jacobians of up to kDenseNewtonLimit
// unknowns; sparse (SparseLU on the non-zeros) for a sparse J and for larger systems.
// The dense path allocates nothing after the first step; Eigen's sparse factorisation
// allocates as it works.
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

// A system implicit Euler can step: its state is a flat vector of doubles.
template <class S>
concept EigenStateSystem = OdeSystem<S> && std::same_as<typename S::State, Eigen::VectorXd>;

// jacobian(J) sets J (resizing it as needed) to df/dx at the system's state and time.
template <class S>
concept DenseJacobianSystem =
    EigenStateSystem<S> && requires(const S& s, Eigen::MatrixXd& j) { s.jacobian(j); };
template <class S>
concept SparseJacobianSystem =
    EigenStateSystem<S> && requires(const S& s, Eigen::SparseMatrix<double>& j) { s.jacobian(j); };

struct ImplicitEulerOptions {
  double newton_tolerance = 1e-10;  // stop once |update| <= tolerance * max(1, |x|) (max norms)
  int max_newton_iterations = 30;
  bool finite_difference_jacobian = false;  // ignore the system's jacobian()
};

// Difference Jacobians of up to this many unknowns are factorised dense: LU of a 100 x 100
// matrix is 0.7 Mflop, less than the bookkeeping of a sparse factorisation at that size.
inline constexpr std::size_t kDenseNewtonLimit = 100;
// An update more than this fraction of the one before says the iteration converges too
// slowly on the old Jacobian: the next iteration refreshes it.
inline constexpr double kRefreshContraction = 0.25;

// What implicit Euler keeps between steps: the Jacobian, the Newton matrix and its factors.
struct ImplicitEulerScratch {
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd newton_matrix;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu;
  Eigen::SparseMatrix<double> sparse_jacobian;
  Eigen::SparseMatrix<double> sparse_newton_matrix;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> sparse_lu;
  std::vector<Eigen::Triplet<double>> non_zeros;
};

namespace detail {

// Forward differences at the system's current state x, whose derivative is f:
// column j is (f(x + d e_j) - f) / d with d = sqrt(eps) max(1, |x_j|), the step that
// balances truncation against round-off. Leaves the system at x. Workspace states 5 and 6.
template <EigenStateSystem S, class AddColumn>
void difference_jacobian(S& sys, const Eigen::VectorXd& x, const Eigen::VectorXd& f,
                         SolverWorkspace<Eigen::VectorXd>& w, AddColumn add_column) {
  Eigen::VectorXd& shifted = w.state(5, sys);
  Eigen::VectorXd& f_shifted = w.state(6, sys);
  shifted = x;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double nudge = 1.4901161193847656e-08 * std::max(1.0, std::abs(x[j]));  // sqrt(2^-52)
    shifted[j] = x[j] + nudge;
    const double d = shifted[j] - x[j];  // the step as represented
    sys.set_state(shifted);
    sys.derivative(f_shifted);
    f_shifted = (f_shifted - f) / d;
    add_column(j, f_shifted);
    shifted[j] = x[j];
  }
  sys.set_state(x);
}

// Takes J at the system's current state x (derivative f) and factorises I - h J.
template <EigenStateSystem S>
void factorise_newton_matrix(S& sys, double h, const Eigen::VectorXd& x, const Eigen::VectorXd& f,
                             const ImplicitEulerOptions& o, ImplicitEulerScratch& s,
                             SolverWorkspace<Eigen::VectorXd>& w, bool& sparse) {
  const auto n = static_cast<Eigen::Index>(x.size());
  const bool analytic_sparse = SparseJacobianSystem<S> && !o.finite_difference_jacobian;
  const bool analytic_dense = DenseJacobianSystem<S> && !o.finite_difference_jacobian;
  sparse = analytic_sparse || (!analytic_dense && static_cast<std::size_t>(n) > kDenseNewtonLimit);
  if (sparse) {
    if constexpr (SparseJacobianSystem<S>) {
      if (analytic_sparse) sys.jacobian(s.sparse_jacobian);
    }
    if (!analytic_sparse) {
      s.non_zeros.clear();
      difference_jacobian(sys, x, f, w, [&](Eigen::Index j, const Eigen::VectorXd& column) {
        for (Eigen::Index i = 0; i < n; ++i) {
          if (column[i] != 0.0) s.non_zeros.emplace_back(i, j, column[i]);
        }
      });
      s.sparse_jacobian.resize(n, n);
      s.sparse_jacobian.setFromTriplets(s.non_zeros.begin(), s.non_zeros.end());
    }
    Eigen::SparseMatrix<double> identity(n, n);
    identity.setIdentity();
    s.sparse_newton_matrix = identity - h * s.sparse_jacobian;
    s.sparse_lu.compute(s.sparse_newton_matrix);
    if (s.sparse_lu.info() != Eigen::Success) {
      throw std::runtime_error("implicit_euler: the Newton matrix I - hJ is singular at t = " +
                               std::to_string(sys.time()));
    }
    return;
  }
  if constexpr (DenseJacobianSystem<S>) {
    if (analytic_dense) sys.jacobian(s.jacobian);
  }
  if (!analytic_dense) {
    s.jacobian.resize(n, n);
    difference_jacobian(sys, x, f, w, [&](Eigen::Index j, const Eigen::VectorXd& column) { s.jacobian.col(j) = column; });
  }
  s.newton_matrix = -h * s.jacobian;
  s.newton_matrix.diagonal().array() += 1.0;
  s.dense_lu.compute(s.newton_matrix);
}

}  // namespace detail

// One implicit Euler step of h. Throws std::runtime_error when Newton's method does not
// converge (h too large for the nonlinearity) or the Newton matrix is singular; the system
// is then left at its start. Workspace states: 0 x0, 1 the iterate, 2 its derivative,
// 3 the residual, 4 the update, 5-6 difference-Jacobian scratch.
// This overload keeps its matrices in `s`, for a method built on the step (bdf2.hpp).
template <EigenStateSystem S>
void implicit_euler_step(S& sys, double h, SolverWorkspace<Eigen::VectorXd>& w, ImplicitEulerScratch& s,
                         const ImplicitEulerOptions& o = {}) {
  Eigen::VectorXd& x0 = w.state(0, sys);
  Eigen::VectorXd& x = w.state(1, sys);
  Eigen::VectorXd& f = w.state(2, sys);
  Eigen::VectorXd& residual = w.state(3, sys);
  Eigen::VectorXd& update = w.state(4, sys);
  const double t = sys.time();
  sys.get_state(x0);
  x = x0;
  sys.set_time(t + h);
  bool sparse = false;
  bool refresh = true;
  double previous = 0.0;
  for (int iteration = 0;; ++iteration) {
    if (iteration == o.max_newton_iterations) {
      sys.set_state(x0);
      sys.set_time(t);
      throw std::runtime_error("implicit_euler: Newton's method did not converge in " +
                               std::to_string(o.max_newton_iterations) + " iterations at t = " + std::to_string(t) +
                               " with h = " + std::to_string(h));
    }
    sys.set_state(x);
    sys.derivative(f);
    residual = x - x0;
    residual -= h * f;
    if (refresh) detail::factorise_newton_matrix(sys, h, x, f, o, s, w, sparse);
    if (sparse) {
      update = s.sparse_lu.solve(residual);
    } else {
      update = s.dense_lu.solve(residual);
    }
    x -= update;
    const double size = update.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(size)) {
      sys.set_state(x0);
      sys.set_time(t);
      throw std::runtime_error("implicit_euler: the Newton matrix I - hJ is singular at t = " + std::to_string(t) +
                               " with h = " + std::to_string(h));
    }
    if (size <= o.newton_tolerance * std::max(1.0, x.lpNorm<Eigen::Infinity>())) break;
    refresh = iteration > 0 && size > kRefreshContraction * previous;
    previous = size;
  }
  sys.set_state(x);
}

template <EigenStateSystem S>
void implicit_euler_step(S& sys, double h, SolverWorkspace<Eigen::VectorXd>& w, const ImplicitEulerOptions& o = {}) {
  implicit_euler_step(sys, h, w, w.template solver_scratch<ImplicitEulerScratch>(), o);
}

}  // namespace plume
