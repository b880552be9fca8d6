#pragma once
// Adaptive steps with an embedded Runge-Kutta pair (Dormand-Prince 5(4), Bogacki-Shampine
// 3(2)): each step computes the solution x1 (order p, from b) and an embedded one z1
// (order q < p, from b_hat) from the same stages. Their difference estimates the local
// error of the lower-order one, and
//   err = max_i |x1_i - z1_i| / (atol + rtol max(|x0_i|, |x1_i|))
// decides: err <= 1 accepts the step and keeps x1 (local extrapolation), err > 1 rejects it
// and retries from x0. Either way the next step is
//   h_new = h * clamp(safety * err^(-1/(q+1)), min_factor, max_factor)
// since the error of the order-q solution scales as h^(q+1); right after a rejection the
// step may not grow (Hairer, Norsett & Wanner, Solving ODEs I, II.4).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "core/butcher_tableau.hpp"
#include "core/ode_system.hpp"
#include "core/solver_workspace.hpp"

namespace plume {

struct AdaptiveOptions {
  double absolute_tolerance = 1e-6;
  double relative_tolerance = 1e-6;
  double initial_step = 0.0;  // 0: chosen by starting_step()
  double min_step = 0.0;      // a step that must shrink below this ends the run; 0: none
  double max_step = std::numeric_limits<double>::infinity();
  double safety = 0.9;        // aim a little below the tolerance, so the next step rarely fails
  double min_factor = 0.2;    // the most a step may shrink, and grow, at once
  double max_factor = 5.0;
  std::size_t max_steps = 1'000'000;  // accepted and rejected together
};

enum class AdaptiveStatus {
  reached_end,
  step_too_small,  // below min_step, or too small to advance t at all
  too_many_steps,
};

struct AdaptiveResult {
  AdaptiveStatus status = AdaptiveStatus::reached_end;
  std::size_t accepted = 0;
  std::size_t rejected = 0;
  std::size_t derivative_evaluations = 0;
  double next_step = 0.0;  // what the controller proposes after the last step
};

namespace detail {

inline void check(const ButcherTableau& pair, const AdaptiveOptions& o) {
  if (!pair.embedded()) {
    throw std::invalid_argument("adaptive steps need an embedded pair: tableau \"" + pair.name + "\" has no b_hat");
  }
  if (pair.embedded_order < 1) {
    throw std::invalid_argument("tableau \"" + pair.name + "\": b_hat is not even first order");
  }
  if (!(o.absolute_tolerance >= 0.0 && o.relative_tolerance >= 0.0 &&
        o.absolute_tolerance + o.relative_tolerance > 0.0)) {
    throw std::invalid_argument("adaptive steps need non-negative tolerances, not both zero");
  }
  if (!(o.max_step > 0.0 && o.min_step >= 0.0 && o.min_step <= o.max_step && o.initial_step >= 0.0)) {
    throw std::invalid_argument("adaptive steps need 0 <= min_step <= max_step, max_step > 0 and initial_step >= 0");
  }
  if (!(o.safety > 0.0 && o.safety <= 1.0 && o.min_factor > 0.0 && o.min_factor < 1.0 && o.max_factor > 1.0)) {
    throw std::invalid_argument("adaptive steps need 0 < safety <= 1 and min_factor < 1 < max_factor");
  }
}

}  // namespace detail

// A first step of at most `remaining` for a method of order p, from the system's current
// state x0 and its slope f0, after Hairer's rule: scale x0 and f0 by the tolerances
// (d0 = |x0|, d1 = |f0|), try h0 = 0.01 d0/d1, take an Euler step of h0 to see how fast the
// slope turns (d2 = |f(x0 + h0 f0) - f0| / h0), and pick h with h^(p+1) max(d1, d2) = 0.01.
// One derivative evaluation; leaves the system as it found it. Workspace states 1 and 2
// serve as scratch.
template <OdeSystem S>
double starting_step(S& sys, int order, double remaining, const AdaptiveOptions& o, const typename S::State& x0,
                     const typename S::State& slope, SolverWorkspace<typename S::State>& w) {
  using A = typename S::Algebra;
  auto& trial = w.state(1, sys);
  auto& turn = w.state(2, sys);
  const double atol = o.absolute_tolerance, rtol = o.relative_tolerance;
  const double d0 = A::scaled_norm(x0, x0, atol, rtol);
  const double d1 = A::scaled_norm(slope, x0, atol, rtol);
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  h0 = std::min({h0, o.max_step, remaining});
  const double t = sys.time();
  const typename S::State* const slope_only[] = {&slope};
  const double one[] = {1.0};
  A::combine_n(trial, x0, h0, one, slope_only);
  sys.set_state(trial);
  sys.set_time(t + h0);
  sys.derivative(turn);
  const double minus_one[] = {-1.0};
  A::combine_n(turn, turn, 1.0, minus_one, slope_only);  // f(x0 + h0 f0) - f0
  const double d2 = A::scaled_norm(turn, x0, atol, rtol) / h0;
  sys.set_state(x0);
  sys.set_time(t);
  const double d = std::max(d1, d2);
  const double h1 = d <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / d, 1.0 / (order + 1));
  return std::min({100.0 * h0, h1, o.max_step, remaining});
}

// Integrates sys from its current time to t_end (> its time) with the embedded pair and
// returns what it took; observe(t, x) sees each accepted step's end. The system is left at
// t_end, or where the run stopped. Workspace states: 0 the step's start, 1 its solution,
// 2 the embedded solution, 3.. the stages.
template <OdeSystem S, class Observer>
AdaptiveResult integrate_adaptive(const ButcherTableau& pair, S& sys, double t_end, const AdaptiveOptions& o,
                                  SolverWorkspace<typename S::State>& w, Observer&& observe) {
  using A = typename S::Algebra;
  detail::check(pair, o);
  const std::size_t stages = pair.stages();
  const bool fsal = pair.first_same_as_last();
  const float exponent = -1.0f / float(std::min(pair.order, pair.embedded_order) + 1);
  const double atol = o.absolute_tolerance, rtol = o.relative_tolerance;

  auto& x0 = w.state(0, sys);
  auto& x1 = w.state(1, sys);
  auto& z1 = w.state(2, sys);
  const auto k = w.states(3, stages, sys);
  auto& first_slope = w.state(3, sys);
  auto& last_slope = w.state(3 + stages - 1, sys);

  AdaptiveResult result;
  double t = sys.time();
  if (!(t_end > t)) return result;
  sys.get_state(x0);
  sys.derivative(first_slope);
  ++result.derivative_evaluations;
  double h = o.initial_step;
  if (h == 0.0) {
    h = starting_step(sys, pair.order, t_end - t, o, x0, first_slope, w);
    ++result.derivative_evaluations;
  }
  h = std::min(h, o.max_step);
  bool slope_current = true;  // first_slope holds f(x0, t)
  bool just_rejected = false;

  while (true) {
    if (result.accepted + result.rejected >= o.max_steps) {
      result.status = AdaptiveStatus::too_many_steps;
      break;
    }
    // Stretch a step that would stop just short of t_end, rather than leave a sliver.
    const bool last = t + 1.01 * h >= t_end;
    if (last) h = t_end - t;
    if (h < o.min_step || t + h == t) {
      result.status = AdaptiveStatus::step_too_small;
      break;
    }
    if (!slope_current) {
      sys.derivative(first_slope);
      ++result.derivative_evaluations;
    }
    // An InPlaceSystem takes the stages' trial states and the solution straight into its
    // state, with no copy a stage (the same bits either way).
    auto& y = [&]() -> typename S::State& {
      if constexpr (InPlaceSystem<S>) {
        return sys.state();
      } else {
        return x1;
      }
    }();
    for (std::size_t i = 1; i < stages; ++i) {
      A::combine_n(y, x0, h, std::span(pair.a[i]).first(i), k.first(i));
      if constexpr (!InPlaceSystem<S>) sys.set_state(y);
      sys.set_time(t + pair.c[i] * h);
      sys.derivative(w.state(3 + i, sys));
    }
    result.derivative_evaluations += stages - 1;
    // A first-same-as-last pair's last stage was taken at the solution itself (its row of A
    // is b, and b's last weight is 0), so y already holds x0 + h sum_j b_j k_j.
    if (!fsal) A::combine_n(y, x0, h, pair.b, k);
    // An algebra that measures the error from the stages (EigenAlgebra's
    // embedded_error_ratio) takes one pass; the others form the embedded solution first.
    const double err = [&] {
      if constexpr (requires { A::embedded_error_ratio(y, x0, h, pair.b, *pair.b_hat, k, atol, rtol); }) {
        return A::embedded_error_ratio(y, x0, h, pair.b, *pair.b_hat, k, atol, rtol);
      } else {
        A::combine_n(z1, x0, h, *pair.b_hat, k);
        return A::error_ratio(y, z1, x0, atol, rtol);
      }
    }();
    // err is NaN when the stages overflowed: reject and shrink as much as allowed.
    // The factor in float: a controller needs it to a few digits, and powf costs a
    // fraction of pow (an err beyond float's range gives 0 or inf, which the clamp bounds).
    double factor = err == 0.0 ? o.max_factor
                               : std::isnan(err) ? o.min_factor
                                                 : std::clamp(o.safety * double(std::pow(float(err), exponent)),
                                                              o.min_factor, o.max_factor);
    if (err <= 1.0) {
      ++result.accepted;
      t = last ? t_end : t + h;
      if constexpr (!InPlaceSystem<S>) sys.set_state(y);
      sys.set_time(t);
      A::copy(x0, y);
      if (fsal) {
        A::copy(first_slope, last_slope);  // f(x1, t + h), the last stage
      }
      slope_current = fsal;
      if (just_rejected) factor = std::min(factor, 1.0);
      just_rejected = false;
      h = std::min(h * factor, o.max_step);
      observe(t, y);
      if (last) break;
    } else {
      ++result.rejected;
      sys.set_state(x0);
      sys.set_time(t);
      slope_current = true;  // x0 and t are unchanged
      just_rejected = true;
      h *= factor;
    }
  }
  result.next_step = h;
  return result;
}

template <OdeSystem S>
AdaptiveResult integrate_adaptive(const ButcherTableau& pair, S& sys, double t_end, const AdaptiveOptions& o,
                                  SolverWorkspace<typename S::State>& w) {
  return integrate_adaptive(pair, sys, t_end, o, w, [](double, const typename S::State&) {});
}

}  // namespace plume
