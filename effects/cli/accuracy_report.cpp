#include "effects/cli/accuracy_report.hpp"

#include <charconv>
#include <vector>

namespace plume::cli {
namespace {

template <class Number>
void append(std::string& out, Number value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

std::vector<StudyRun> runs_of(const StudyResult& result, const std::string& problem, const std::string& method) {
  std::vector<StudyRun> runs;
  for (const StudyRun& r : result.runs) {
    if (r.problem == problem && r.method == method) runs.push_back(r);
  }
  return runs;
}

// The run of `method` on the problem and at the step or tolerance of `like`.
const StudyRun* matching_run(const StudyResult& result, const StudyRun& like, const std::string& method) {
  for (const StudyRun& r : result.runs) {
    if (r.problem != like.problem || r.method != method) continue;
    if (like.tolerance ? r.tolerance == like.tolerance : (!r.tolerance && r.dt == like.dt)) return &r;
  }
  return nullptr;
}

void print_peer_half(std::FILE* out, const StudyRun& r) {
  std::fprintf(out, "%-14s error %9.3e in %9.3e s", r.method.c_str(), r.error, r.seconds);
  if (r.tolerance) std::fprintf(out, " (%zu steps, %zu rejected)", r.steps, r.rejected);
}

// Beside a tableau's fitted slope, the order its coefficients satisfy by the order
// conditions, with the embedded weights' in parentheses: "conditions 5(4)".
void print_order_conditions(std::FILE* out, const AccuracyMethod& method) {
  if (method.kind != AccuracyMethod::Kind::tableau && method.kind != AccuracyMethod::Kind::adaptive) return;
  std::fprintf(out, " conditions %d", method.tableau.order);
  if (method.tableau.embedded()) std::fprintf(out, "(%d)", method.tableau.embedded_order);
}

}  // namespace

void print_run_table(std::FILE* out, const StudyResult& result) {
  std::fprintf(out, "%-13s %-16s %11s %7s %8s %8s %9s %10s %10s %s\n", "problem", "method", "dt", "tol", "steps",
               "rejected", "f_evals", "error", "seconds", "stable");
  for (const StudyRun& r : result.runs) {
    char tolerance[16] = "-";
    if (r.tolerance) std::snprintf(tolerance, sizeof tolerance, "%.0e", *r.tolerance);
    std::fprintf(out, "%-13s %-16s %11.5g %7s %8zu %8zu %9zu %10.3e %10.3e %s\n", r.problem.c_str(), r.method.c_str(),
                 r.dt, tolerance, r.steps, r.rejected, r.derivative_evaluations, r.error, r.seconds,
                 r.stable ? "yes" : "no");
  }
}

void print_fitted_orders(std::FILE* out, const StudyPlan& plan, const StudyResult& result) {
  for (const ReferenceProblem* problem : plan.problems) {
    for (const AccuracyMethod& method : plan.methods) {
      const std::vector<StudyRun> runs = runs_of(result, std::string(problem->name), method.name);
      if (runs.empty()) continue;
      const std::string name(problem->name);
      if (const auto slope = fitted_order(runs)) {
        std::fprintf(out, "order %s %s %.2f", name.c_str(), method.name.c_str(), *slope);
      } else {
        std::fprintf(out, "order %s %s n/a", name.c_str(), method.name.c_str());
      }
      print_order_conditions(out, method);
      std::fprintf(out, "\n");
    }
  }
}

void print_peer_lines(std::FILE* out, const StudyPlan& plan, const StudyResult& result) {
  for (const AccuracyMethod& peer : plan.methods) {
    if (peer.peer_of.empty()) continue;
    for (const StudyRun& theirs : result.runs) {
      if (theirs.method != peer.name) continue;
      const StudyRun* ours = matching_run(result, theirs, peer.peer_of);
      if (ours == nullptr) continue;
      char setting[32];
      if (theirs.tolerance) {
        std::snprintf(setting, sizeof setting, "tol %.0e", *theirs.tolerance);
      } else {
        std::snprintf(setting, sizeof setting, "dt %.5g", theirs.dt);
      }
      std::fprintf(out, "peer %-13s %-12s ", theirs.problem.c_str(), setting);
      print_peer_half(out, *ours);
      std::fprintf(out, " | ");
      print_peer_half(out, theirs);
      std::fprintf(out, " | time odeint/plume %.2f\n", ours->seconds > 0.0 ? theirs.seconds / ours->seconds : 0.0);
    }
  }
}

void print_energy_lines(std::FILE* out, const StudyPlan& plan, const StudyResult& result) {
  for (const AccuracyMethod& method : plan.methods) {
    if (!method.implicit()) continue;
    for (const StudyRun& r : result.runs) {
      if (r.method != method.name || !r.energy_kept) continue;
      std::fprintf(out, "energy %-13s %-14s dt %-8.5g kept %.6f\n", r.problem.c_str(), r.method.c_str(), r.dt,
                   *r.energy_kept);
    }
  }
}

void print_skipped(std::FILE* out, const StudyResult& result) {
  for (const StudySkip& s : result.skipped) {
    std::fprintf(out, "skipped %s %s: %s\n", s.problem.c_str(), s.method.c_str(), s.reason.c_str());
  }
}

std::string study_csv(const StudyResult& result) {
  std::string csv = "problem,method,dt,tol,steps,rejected,f_evals,error,seconds,stable\n";
  for (const StudyRun& r : result.runs) {
    csv += r.problem;
    csv += ',';
    csv += r.method;
    csv += ',';
    append(csv, r.dt);
    csv += ',';
    if (r.tolerance) append(csv, *r.tolerance);
    csv += ',';
    append(csv, r.steps);
    csv += ',';
    append(csv, r.rejected);
    csv += ',';
    append(csv, r.derivative_evaluations);
    csv += ',';
    append(csv, r.error);
    csv += ',';
    append(csv, r.seconds);
    csv += r.stable ? ",true\n" : ",false\n";
  }
  return csv;
}

}  // namespace plume::cli
