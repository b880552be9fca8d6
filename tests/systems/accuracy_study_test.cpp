// The accuracy study: its order fit on known data, and a small real study whose fitted
// orders, stability marks and skips follow from the methods' theory.
#include "systems/reference/accuracy_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace plume {
namespace {

StudyRun synthetic(double dt, double error) {
  StudyRun run;
  run.dt = dt;
  run.error = error;
  run.stable = std::isfinite(error) && error <= kBlowUpError;
  run.round_off = error < kRoundOffError;
  return run;
}

TEST(FittedOrder, IsTheSlopeOfLogErrorAgainstLogStep) {
  std::vector<StudyRun> runs;
  for (double dt : {0.1, 0.05, 0.025, 0.0125}) runs.push_back(synthetic(dt, 3.0 * std::pow(dt, 4)));
  EXPECT_NEAR(*fitted_order(runs), 4.0, 1e-12);
}

TEST(FittedOrder, LeavesOutBlownUpAndRoundOffRuns) {
  std::vector<StudyRun> runs = {synthetic(0.2, std::numeric_limits<double>::infinity()), synthetic(0.1, 5.0),
                                synthetic(0.05, 1e-3), synthetic(0.025, 2.5e-4), synthetic(0.0125, 6.25e-5),
                                synthetic(0.001, 1e-13)};
  EXPECT_NEAR(*fitted_order(runs), 2.0, 1e-12);
}

TEST(FittedOrder, NeedsTwoUsableStepSizes) {
  EXPECT_FALSE(fitted_order(std::vector<StudyRun>{synthetic(0.1, 1e-3)}).has_value());
  EXPECT_FALSE(fitted_order(std::vector<StudyRun>{synthetic(0.1, 1e-3), synthetic(0.1, 1e-3)}).has_value());
  EXPECT_FALSE(fitted_order(std::vector<StudyRun>{synthetic(0.1, 1e-3), synthetic(0.05, 1e-14)}).has_value());
}

TEST(AccuracyStudy, FixedStepsEndExactlyAtTheEnd) {
  EXPECT_EQ(steps_for(1.0, 0.1), 10u);
  EXPECT_EQ(steps_for(2.0 * 3.141592653589793, 0.1), 63u);
  EXPECT_EQ(steps_for(1.0, 5.0), 1u);
}

TEST(AccuracyStudy, MethodsHaveUniqueNamesAndPeers) {
  std::set<std::string> names;
  for (const AccuracyMethod& m : accuracy_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    if (!m.peer_of.empty()) {
      EXPECT_NE(find_accuracy_method(m.peer_of), nullptr) << m.name;
    }
  }
  EXPECT_EQ(names.size(), 16u);
  EXPECT_EQ(find_accuracy_method("odeint_rk4")->peer_of, "rk4");
  EXPECT_EQ(find_accuracy_method("odeint_dopri5")->peer_of, "dopri54");
  EXPECT_TRUE(find_accuracy_method("dopri54")->adaptive());
  EXPECT_FALSE(find_accuracy_method("dopri5")->adaptive());
  EXPECT_TRUE(find_accuracy_method("verlet")->needs_second_order());
}

TEST(AccuracyStudy, ReportsTheEnergyTheImplicitMethodsKeep) {
  // On the circle implicit Euler multiplies |x|^2 by exactly 1 / (1 + h^2) a step; BDF2 keeps
  // far more at the same step: it loses ~h^4/2 a step, and 1 / (1 + h^2) once, in the
  // implicit Euler step that starts it. The decay has no energy to report.
  StudyPlan plan;
  plan.problems = {find_reference_problem("circle"), find_reference_problem("decay")};
  for (const char* name : {"implicit_euler", "bdf2"}) plan.methods.push_back(*find_accuracy_method(name));
  EXPECT_TRUE(plan.methods[0].implicit() && plan.methods[1].implicit());
  EXPECT_FALSE(find_accuracy_method("rk4")->implicit());
  plan.steps = {0.1, 0.05};
  plan.repeats = 1;
  const StudyResult result = run_study(plan);
  for (const StudyRun& euler : result.runs) {
    if (euler.method != "implicit_euler") continue;
    if (euler.problem == "decay") {
      EXPECT_FALSE(euler.energy_kept.has_value());
      continue;
    }
    ASSERT_TRUE(euler.energy_kept.has_value());
    EXPECT_NEAR(*euler.energy_kept, std::pow(1.0 + euler.dt * euler.dt, -static_cast<double>(euler.steps)), 1e-9);
    const auto bdf2 = std::find_if(result.runs.begin(), result.runs.end(), [&](const StudyRun& r) {
      return r.method == "bdf2" && r.problem == euler.problem && r.dt == euler.dt;
    });
    ASSERT_NE(bdf2, result.runs.end());
    ASSERT_TRUE(bdf2->energy_kept.has_value());
    EXPECT_GT(*bdf2->energy_kept, 0.975) << "dt " << euler.dt;
    EXPECT_LT(*euler.energy_kept, 0.8) << "dt " << euler.dt;
  }
}

TEST(AccuracyStudy, MeasuresOrdersMarksBlowUpsAndSkipsWhatCannotRun) {
  StudyPlan plan;
  plan.problems = {find_reference_problem("circle"), find_reference_problem("stiff_pair")};
  for (const char* name : {"euler", "rk4", "verlet", "dopri54"}) plan.methods.push_back(*find_accuracy_method(name));
  plan.steps = {0.04, 0.02, 0.01, 0.005};
  plan.tolerances = {1e-4, 1e-6, 1e-8};
  plan.repeats = 1;
  const StudyResult result = run_study(plan);
  ASSERT_EQ(result.skipped.size(), 1u);
  EXPECT_EQ(result.skipped[0].problem, "stiff_pair");
  EXPECT_EQ(result.skipped[0].method, "verlet");
  // circle: 3 fixed methods x 4 steps + 3 tolerances; stiff_pair: 2 x 4 + 3.
  ASSERT_EQ(result.runs.size(), 15u + 11u);

  const auto runs_of = [&](const std::string& problem, const std::string& method) {
    std::vector<StudyRun> out;
    for (const StudyRun& r : result.runs) {
      if (r.problem == problem && r.method == method) out.push_back(r);
    }
    return out;
  };
  EXPECT_NEAR(*fitted_order(runs_of("circle", "euler")), 1.0, 0.15);
  EXPECT_NEAR(*fitted_order(runs_of("circle", "rk4")), 4.0, 0.15);
  EXPECT_NEAR(*fitted_order(runs_of("circle", "verlet")), 2.0, 0.15);
  EXPECT_GT(*fitted_order(runs_of("circle", "dopri54")), 4.0);

  // Euler on the stiff pair: h = 0.04 is past 2/100 and blows up, 0.01 and 0.005 are stable
  // (at 0.02 the fast mode's factor is |1 - 100 h| = 1, neither growing nor decaying).
  const std::vector<StudyRun> stiff_euler = runs_of("stiff_pair", "euler");
  ASSERT_EQ(stiff_euler.size(), 4u);
  EXPECT_FALSE(stiff_euler[0].stable);
  EXPECT_TRUE(stiff_euler[2].stable);
  EXPECT_TRUE(stiff_euler[3].stable);
  for (const StudyRun& r : result.runs) {
    EXPECT_GT(r.seconds, 0.0);
    EXPECT_GT(r.derivative_evaluations, 0u);
    if (r.method == "dopri54") {
      ASSERT_TRUE(r.tolerance.has_value());
      EXPECT_DOUBLE_EQ(r.dt * static_cast<double>(r.steps), r.problem == "circle" ? 2.0 * 3.141592653589793 : 1.0);
    } else {
      EXPECT_FALSE(r.tolerance.has_value());
    }
  }
}

}  // namespace
}  // namespace plume
