#include "systems/reference/reference_problems.hpp"

#include <Eigen/Core>
#include <array>
#include <limits>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/counting_system.hpp"
#include "core/integrator.hpp"
#include "core/integrators/adaptive_runge_kutta.hpp"
#include "core/integrators/explicit_runge_kutta.hpp"
#include "systems/reference/circle.hpp"
#include "systems/reference/damped_spring.hpp"
#include "systems/reference/decay.hpp"
#include "systems/reference/kepler.hpp"
#include "systems/reference/projectile.hpp"
#include "systems/reference/stiff_pair.hpp"

namespace plume {
namespace {

namespace odeint = boost::numeric::odeint;
using Vector = Eigen::VectorXd;
// Odeint on the same Eigen vectors Plume steps, through its vector-space algebra.
using OdeintRk4 = odeint::runge_kutta4<Vector, double, Vector, double, odeint::vector_space_algebra>;
using OdeintDopri5 = odeint::runge_kutta_dopri5<Vector, double, Vector, double, odeint::vector_space_algebra>;

constexpr std::size_t kMaxAdaptiveSteps = 1'000'000;

// The system as Odeint calls it, dx = f(x, t), through the same Plume interface (and so at
// the same cost per evaluation) as Plume's own solvers.
template <class System>
auto odeint_rhs(System& sys) {
  return [&sys](const Vector& x, Vector& dx, double t) {
    sys.set_state(x);
    sys.set_time(t);
    sys.derivative(dx);
  };
}

// Out of line and flattened, as Plume's explicit fixed-step loops are (run_flattened_steps),
// so both are optimised alike. The stepper holds only its stages' scratch, sized on its first
// step: one per problem (and so per dimension) and thread is kept between runs, as Plume's
// workspace is (kept_workspace), so neither side's time is its first step's allocations.
template <class System>
[[gnu::noinline, gnu::flatten]] void run_odeint_rk4(System& sys, std::size_t steps, double h) {
  thread_local OdeintRk4 stepper;
  Vector x;
  sys.get_state(x);
  double t = sys.time();
  const auto rhs = odeint_rhs(sys);
  for (std::size_t i = 0; i < steps; ++i) {
    stepper.do_step(rhs, x, t, h);
    t += h;
  }
  sys.set_state(x);
  sys.set_time(t);
}

using OdeintControlledDopri5 = odeint::result_of::make_controlled<OdeintDopri5>::type;

// Odeint's integrate_adaptive loop, counting rejections, from the first step Plume's own
// adaptive solver would take. Returns false when it did not reach t_end. The controlled
// stepper is kept between runs at the same tolerance on the same problem, as Plume's
// workspace is (kept_workspace), and reset at the start of each: its only memory of a run is
// the first-same-as-last slope, which reset() discards. Out of line and flattened, as
// Plume's adaptive loop is (run_flattened_adaptive).
template <class System>
[[gnu::noinline, gnu::flatten]] bool run_odeint_dopri5(System& sys, double t_end, double tolerance, SolverWorkspace<Vector>& w, RunOutcome& out) {
  thread_local std::optional<OdeintControlledDopri5> kept;
  thread_local double kept_tolerance = 0.0;
  if (!kept || kept_tolerance != tolerance) {
    kept.emplace(odeint::make_controlled(tolerance, tolerance, OdeintDopri5()));
    kept_tolerance = tolerance;
  }
  OdeintControlledDopri5& stepper = *kept;
  stepper.reset();
  Vector x, slope;
  sys.get_state(x);
  slope.resize(x.size());
  double t = sys.time();
  AdaptiveOptions options;
  options.absolute_tolerance = options.relative_tolerance = tolerance;
  sys.derivative(slope);
  double dt = starting_step(sys, tableaux::dormand_prince54().order, t_end - t, options, x, slope, w);
  const auto rhs = odeint_rhs(sys);
  while (t_end - t > std::numeric_limits<double>::epsilon()) {
    if (out.steps + out.rejected >= kMaxAdaptiveSteps) return false;
    if (t + dt > t_end) dt = t_end - t;
    if (stepper.try_step(rhs, x, t, dt) == odeint::success) {
      ++out.steps;
    } else {
      ++out.rejected;
    }
  }
  sys.set_state(x);
  sys.set_time(t);
  return true;
}

// The loop of a fixed-step run in a function of its own: the compiler then inlines and
// optimises each method's step inside it, however many methods run_problem instantiates.
// `taken` counts the steps done, also when one throws.
template <class System, class Step>
[[gnu::noinline]] void run_fixed_steps(System& sys, std::size_t steps, double h,
                                       SolverWorkspace<typename System::State>& w, Step one_step,
                                       std::size_t& taken) {
  for (; taken < steps; ++taken) one_step(sys, h, w);
}

// The same loop flattened, for the explicit methods: everything their step calls (the
// system, the workspace's states, the algebra's combinations, Eigen's loops) is inlined, as
// the compiler does with Odeint's header-only stepper; on states of a few entries a call
// costs as much as the arithmetic it makes. The implicit methods keep the plain loop: their
// Newton solves would make it large and slow to compile for no gain.
template <class System, class Step>
[[gnu::noinline, gnu::flatten]] void run_flattened_steps(System& sys, std::size_t steps, double h,
                                                         SolverWorkspace<typename System::State>& w, Step one_step,
                                                         std::size_t& taken) {
  for (; taken < steps; ++taken) one_step(sys, h, w);
}

// An adaptive run flattened likewise: Odeint's controlled stepper is header-only and
// inlined into its loop, so Plume's controller loop is given the same treatment.
template <class System>
[[gnu::noinline, gnu::flatten]] AdaptiveResult run_flattened_adaptive(const ButcherTableau& pair, System& sys,
                                                                      double t_end, const AdaptiveOptions& options,
                                                                      SolverWorkspace<typename System::State>& w) {
  return integrate_adaptive(pair, sys, t_end, options, w);
}

// The workspace of the explicit runs on one problem, fixed-step and adaptive, kept between
// runs as a game keeps its solver's between frames: it holds only stage states, which every
// step writes before it reads them, so a run's result does not depend on the runs before
// it. The implicit runs take a fresh workspace each (their scratch holds history).
template <class Problem>
SolverWorkspace<typename Problem::State>& kept_workspace() {
  thread_local SolverWorkspace<typename Problem::State> w;
  return w;
}

template <class Problem>
RunOutcome run_problem(Problem problem, const AccuracyMethod& method, const RunSettings& settings) {
  using State = typename Problem::State;
  RunOutcome out;
  CountingSystem counted(problem);
  SolverWorkspace<State> w;
  SolverWorkspace<State>& kept = kept_workspace<Problem>();
  const double h = settings.t_end / static_cast<double>(settings.steps);
  bool finished = true;
  try {
    switch (method.kind) {
      case AccuracyMethod::Kind::integrator:
        // The method is chosen once, outside the loop, as in Odeint's loop: the time
        // measured is the integrator's, not a choice made again every step.
        with_integrator(method.integrator, [&](auto integrator) {
          constexpr Integrator m = decltype(integrator)::value;
          const auto one_step = [](auto& sys, double dt, auto& ws) { step<m>(sys, dt, ws); };
          if constexpr (m == Integrator::implicit_euler || m == Integrator::bdf2) {
            run_fixed_steps(counted, settings.steps, h, w, one_step, out.steps);
          } else {
            run_flattened_steps(counted, settings.steps, h, kept, one_step, out.steps);
          }
        });
        break;
      case AccuracyMethod::Kind::tableau:
        run_flattened_steps(
            counted, settings.steps, h, kept,
            [&](auto& sys, double dt, auto& ws) { explicit_runge_kutta_step(method.tableau, sys, dt, ws); }, out.steps);
        break;
      case AccuracyMethod::Kind::adaptive: {
        AdaptiveOptions options;
        options.absolute_tolerance = options.relative_tolerance = settings.tolerance;
        options.max_steps = kMaxAdaptiveSteps;
        const AdaptiveResult r = run_flattened_adaptive(method.tableau, counted, settings.t_end, options, kept);
        out.steps = r.accepted;
        out.rejected = r.rejected;
        finished = r.status == AdaptiveStatus::reached_end;
        break;
      }
      case AccuracyMethod::Kind::odeint_rk4:
        run_odeint_rk4(counted, settings.steps, h);
        out.steps = settings.steps;
        break;
      case AccuracyMethod::Kind::odeint_dopri5:
        finished = run_odeint_dopri5(counted, settings.t_end, settings.tolerance, kept, out);
        break;
    }
  } catch (const std::runtime_error&) {
    finished = false;  // implicit Euler's Newton iteration failed
  }
  out.derivative_evaluations = counted.evaluations();
  State x;
  problem.get_state(x);
  // Against the exact solution at the time the steps reached: n additions of h may miss
  // t_end by a few ulps, which is not the method's error.
  const State exact = problem.exact(problem.time());
  out.solution_size = exact.template lpNorm<Eigen::Infinity>();
  if (finished && x.allFinite()) out.error = (x - exact).template lpNorm<Eigen::Infinity>();
  if constexpr (requires { problem.energy(); }) {
    const double energy = problem.energy();
    problem.set_state(exact);
    if (const double exact_energy = problem.energy(); exact_energy > 0.0 && finished) {
      out.energy_kept = energy / exact_energy;
    }
  }
  return out;
}

template <class Problem, Problem (*make)()>
RunOutcome run_fresh(const AccuracyMethod& method, const RunSettings& settings) {
  return run_problem(make(), method, settings);
}

CircleProblem make_circle() { return CircleProblem(1.0, 0.0); }
DecayProblem make_decay() { return DecayProblem(10.0); }
DampedSpringProblem make_damped_spring() { return DampedSpringProblem(4.0, 0.4); }
ProjectileProblem make_projectile() {
  return ProjectileProblem({0.0, -9.81, 0.0}, 0.5, Eigen::Vector3d::Zero(), {4.0, 6.0, 2.0});
}
KeplerProblem make_kepler() { return KeplerProblem(0.6); }
StiffPairProblem make_stiff_pair() { return StiffPairProblem(0.0, 1.0); }

constexpr double kTwoPi = 2.0 * std::numbers::pi;

constexpr std::array<ReferenceProblem, 6> kProblems = {{
    {"circle", "x' = (x1, -x0) from (1, 0), one revolution", kTwoPi, true,
     run_fresh<CircleProblem, make_circle>},
    {"decay", "x' = -10 x from 1", 1.0, false, run_fresh<DecayProblem, make_decay>},
    {"damped_spring", "x'' = -4 x - 0.4 x' from x = 1, v = 0", 10.0, true,
     run_fresh<DampedSpringProblem, make_damped_spring>},
    {"projectile", "x'' = (0, -9.81, 0) - 0.5 x' from 0 at v = (4, 6, 2)", 1.0, true,
     run_fresh<ProjectileProblem, make_projectile>},
    {"kepler", "q'' = -q/|q|^3 from q = (0.4, 0), p = (0, 2) (e = 0.6), one period", kTwoPi, true,
     run_fresh<KeplerProblem, make_kepler>},
    {"stiff_pair", "x0' = -101 x0 - 100 x1, x1' = x0 from (0, 1): eigenvalues -1, -100", 1.0, false,
     run_fresh<StiffPairProblem, make_stiff_pair>},
}};

}  // namespace

std::span<const ReferenceProblem> reference_problems() { return kProblems; }

const ReferenceProblem* find_reference_problem(std::string_view name) {
  for (const ReferenceProblem& p : kProblems) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace plume
