#include "effects/cli/work_precision_plot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "effects/cli/atomic_output_file.hpp"

extern char** environ;

namespace plume::cli {
namespace {

// Panels side by side, and each panel's size in pixels.
constexpr std::size_t kMaxColumns = 3;
constexpr int kPanelWidth = 640;
constexpr int kPanelHeight = 480;

// A gnuplot single-quoted string: a quote inside is written twice.
std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  out += '\'';
  return out;
}

// Distinct colours, one per method in turn; an Odeint peer takes its Plume method's colour
// with a dashed line, so each pair reads as one.
constexpr std::array<std::string_view, 15> kColours = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf", "#000000", "#aec7e8", "#ffbb78", "#98df8a", "#ff9896"};

// The curve's points: seconds and error of each stable run (a log scale has no place for a
// zero error or a blow-up), in the study's order, coarsest step or loosest tolerance first.
std::string points(const ReferenceProblem& problem, const AccuracyMethod& method, const StudyResult& result) {
  std::string out;
  char line[64];
  for (const StudyRun& r : result.runs) {
    if (r.problem != problem.name || r.method != method.name || !r.stable || !(r.error > 0.0)) continue;
    std::snprintf(line, sizeof line, "%.6e %.6e\n", r.seconds, r.error);
    out += line;
  }
  return out;
}

std::string style(const StudyPlan& plan, std::size_t m) {
  std::size_t colour = m;
  bool dashed = false;
  if (!plan.methods[m].peer_of.empty()) {
    for (std::size_t i = 0; i < plan.methods.size(); ++i) {
      if (plan.methods[i].name == plan.methods[m].peer_of) {
        colour = i;
        dashed = true;
      }
    }
  }
  char text[96];
  std::snprintf(text, sizeof text, "lc rgb '%s' pt %zu dt %d", std::string(kColours[colour % kColours.size()]).c_str(),
                1 + m % 13, dashed ? 2 : 1);
  return text;
}

std::string script(const std::string& output, const StudyPlan& plan, const StudyResult& result) {
  const std::size_t panels = std::max<std::size_t>(1, plan.problems.size());
  const std::size_t columns = std::min(panels, kMaxColumns);
  const std::size_t rows = (panels + columns - 1) / columns;
  std::string s;
  char line[256];
  // Data blocks first, one a curve; curves without a stable run are left out.
  std::vector<std::vector<bool>> drawn(plan.problems.size(), std::vector<bool>(plan.methods.size()));
  for (std::size_t p = 0; p < plan.problems.size(); ++p) {
    for (std::size_t m = 0; m < plan.methods.size(); ++m) {
      const std::string data = points(*plan.problems[p], plan.methods[m], result);
      drawn[p][m] = !data.empty();
      if (data.empty()) continue;
      std::snprintf(line, sizeof line, "$curve_%zu_%zu << EOD\n", p, m);
      s += line + data + "EOD\n";
    }
  }
  std::snprintf(line, sizeof line, "set terminal pngcairo noenhanced size %zu,%zu font 'sans,9'\n",
                columns * kPanelWidth, rows * kPanelHeight);
  s += line;
  s += "set output " + gnuplot_string(output) + "\n";
  std::snprintf(line, sizeof line, "set multiplot layout %zu,%zu title %s\n", rows, columns,
                gnuplot_string("Work-precision: error at t_end against time per run (stable runs; dashed: Boost.Odeint)")
                    .c_str());
  s += line;
  s += "set logscale xy\nset format x '%.0e'\nset format y '%.0e'\nset grid\n"
       "set xlabel 'seconds per run'\nset ylabel 'max-norm error at t_end'\n"
       "set key outside right top spacing 0.9 font 'sans,8'\n";
  for (std::size_t p = 0; p < plan.problems.size(); ++p) {
    s += "set title " + gnuplot_string(plan.problems[p]->name) + "\nplot ";
    bool first = true;
    for (std::size_t m = 0; m < plan.methods.size(); ++m) {
      if (!drawn[p][m]) continue;
      std::snprintf(line, sizeof line, "%s$curve_%zu_%zu using 1:2 with linespoints lw 1.5 %s title ", first ? "" : ", ",
                    p, m, style(plan, m).c_str());
      s += line + gnuplot_string(plan.methods[m].name);
      first = false;
    }
    // A panel where nothing ran stably still gets its axes and title.
    if (first) s += "NaN notitle";
    s += "\n";
  }
  s += "unset multiplot\nunset output\n";
  return s;
}

// Runs `gnuplot script_file` and waits; returns its exit status, or -1 when it could not start.
int run_gnuplot(const std::string& script_file) {
  char program[] = "gnuplot";
  std::string argument = script_file;
  char* argv[] = {program, argument.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, program, nullptr, nullptr, argv, environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

void plot_work_precision(const std::filesystem::path& png, const StudyPlan& plan, const StudyResult& result) {
  AtomicOutputFile image(png);
  // The script goes into a second temporary next to the image, removed whatever happens.
  AtomicOutputFile script_file(png.parent_path() / (png.filename().string() + ".gp"));
  const std::string text = script(image.temporary_path(), plan, result);
  if (std::fputs(text.c_str(), script_file.stream()) == EOF || std::fflush(script_file.stream()) != 0) {
    throw OutputError("cannot write the gnuplot script next to \"" + png.string() + "\": " + std::strerror(errno));
  }
  const int status = run_gnuplot(script_file.temporary_path());
  if (status != 0) {
    throw OutputError("gnuplot could not draw \"" + png.string() + "\"" +
                      (status < 0 ? std::string(" (it did not start)") : " (exit status " + std::to_string(status) + ")"));
  }
  image.commit();
}

}  // namespace plume::cli
