#include "effects/cli/accuracy_command.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "effects/cli/accuracy_report.hpp"
#include "effects/cli/atomic_output_file.hpp"
#include "effects/cli/usage_error.hpp"
#include "effects/cli/work_precision_plot.hpp"
#include "effects/render/program_on_path.hpp"
#include "effects/scene/closest_match.hpp"
#include "effects/scene/tableau_file.hpp"
#include "systems/reference/accuracy_study.hpp"

namespace plume::cli {
namespace {

// Every method the study may run: the built-in ones, then the tableau file's, at fixed
// steps under its name and, for an embedded pair, adaptively as "<name>_adaptive".
std::vector<AccuracyMethod> available_methods(const std::optional<std::string>& tableau_file) {
  const auto builtin = accuracy_methods();
  std::vector<AccuracyMethod> methods(builtin.begin(), builtin.end());
  if (!tableau_file) return methods;
  const ButcherTableau tableau = load_tableau(*tableau_file);
  std::vector<AccuracyMethod> added{tableau_method(tableau)};
  if (tableau.embedded()) {
    added.push_back(adaptive_method(tableau));
    added.back().name += "_adaptive";
  }
  for (const AccuracyMethod& m : added) {
    if (find_accuracy_method(m.name) != nullptr) {
      throw UsageError("--tableau: the tableau's name \"" + tableau.name + "\" makes a method \"" + m.name +
                       "\" that already exists; rename it in " + *tableau_file);
    }
    methods.push_back(m);
  }
  return methods;
}

std::vector<AccuracyMethod> chosen_methods(const AccuracyOptions& options) {
  std::vector<AccuracyMethod> available = available_methods(options.tableau);
  if (options.methods.empty()) return available;
  std::vector<std::string_view> names;
  std::string valid;
  for (const AccuracyMethod& m : available) {
    names.push_back(m.name);
    if (!valid.empty()) valid += ", ";
    valid += m.name;
  }
  std::vector<AccuracyMethod> chosen;
  for (const std::string& name : options.methods) {
    const auto it = std::find_if(available.begin(), available.end(), [&](const AccuracyMethod& m) { return m.name == name; });
    if (it == available.end()) {
      const auto match = closest_match(name, names);
      throw UsageError("unknown method \"" + name + "\"" + (match ? " (did you mean \"" + std::string(*match) + "\"?)" : "") +
                       " (valid: all, " + valid + ")");
    }
    const bool repeated = std::any_of(chosen.begin(), chosen.end(), [&](const AccuracyMethod& m) { return m.name == name; });
    if (!repeated) chosen.push_back(*it);
  }
  return chosen;
}

// A fixed-step run of more than kMaxFixedSteps is refused before it starts.
void check_step_counts(const StudyPlan& plan) {
  if (std::none_of(plan.methods.begin(), plan.methods.end(), [](const auto& m) { return !m.adaptive(); })) return;
  for (const ReferenceProblem* p : plan.problems) {
    const double t_end = plan.t_end.value_or(p->t_end);
    for (double dt : plan.steps) {
      if (t_end / dt > kMaxFixedSteps) {
        char text[160];
        std::snprintf(text, sizeof text, "--dt %g on %s would take %.3g steps (at most %.0e)", dt,
                      std::string(p->name).c_str(), t_end / dt, kMaxFixedSteps);
        throw UsageError(text);
      }
    }
  }
}

StudyPlan plan_of(const AccuracyOptions& options) {
  StudyPlan plan;
  if (options.problems.empty()) {
    for (const ReferenceProblem& p : reference_problems()) plan.problems.push_back(&p);
  } else {
    for (const std::string& name : options.problems) {
      const ReferenceProblem* p = find_reference_problem(name);
      if (std::find(plan.problems.begin(), plan.problems.end(), p) == plan.problems.end()) plan.problems.push_back(p);
    }
  }
  plan.methods = chosen_methods(options);
  if (!options.steps.empty()) plan.steps = options.steps;
  if (!options.tolerances.empty()) plan.tolerances = options.tolerances;
  plan.t_end = options.t_end;
  plan.repeats = options.repeats;
  check_step_counts(plan);
  return plan;
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  char text[32];
  for (double v : values) {
    std::snprintf(text, sizeof text, "%s%g", out.empty() ? "" : " ", v);
    out += text;
  }
  return out;
}

std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void print_header(std::FILE* out, const StudyPlan& plan) {
  const bool fixed = std::any_of(plan.methods.begin(), plan.methods.end(), [](const auto& m) { return !m.adaptive(); });
  const bool adaptive = std::any_of(plan.methods.begin(), plan.methods.end(), [](const auto& m) { return m.adaptive(); });
  std::string settings;
  if (fixed) settings += "; fixed steps dt " + joined(plan.steps);
  if (adaptive) settings += "; tolerances " + joined(plan.tolerances) + " (absolute and relative)";
  std::fprintf(out, "plume accuracy: %s x %s%s\n", counted(plan.problems.size(), "problem", "problems").c_str(),
               counted(plan.methods.size(), "method", "methods").c_str(), settings.c_str());
  std::fprintf(out, "error: max-norm distance from the exact solution at t_end; seconds: one run, median of %d;\n",
               plan.repeats);
  std::fprintf(out, "%sstable: error finite and at most %g\n\n", adaptive ? "dt of an adaptive run: its mean step; " : "",
               kBlowUpError);
}

}  // namespace

void accuracy(const AccuracyOptions& options, std::FILE* out) {
  const StudyPlan plan = plan_of(options);
  // Outputs are checked before the study runs, so a bad path fails at once.
  std::optional<AtomicOutputFile> csv;
  if (options.csv) csv.emplace(*options.csv);
  if (options.plot && !program_on_path("gnuplot")) {
    throw OutputError("--plot needs the gnuplot program, which is not on PATH (on Debian: apt-get install gnuplot-nox)");
  }
  if (options.plot) AtomicOutputFile probe(*options.plot);  // the folder is writable

  const StudyResult result = run_study(plan);

  print_header(out, plan);
  print_run_table(out, result);
  std::fprintf(out, "\n");
  print_fitted_orders(out, plan, result);
  std::fprintf(out, "\n");
  print_peer_lines(out, plan, result);
  print_energy_lines(out, plan, result);
  print_skipped(out, result);

  if (csv) {
    const std::string text = study_csv(result);
    std::fputs(text.c_str(), csv->stream());
    csv->commit();
  }
  if (options.plot) plot_work_precision(*options.plot, plan, result);
}

}  // namespace plume::cli
