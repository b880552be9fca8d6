#pragma once
// The work-precision diagram of an accuracy study, drawn by gnuplot: for each problem, the
// error at t_end against the seconds a run took, log against log, one curve per method
// through its step sizes or tolerances. Lower left is better: the curves show what each
// extra digit of accuracy costs in time.
#include <filesystem>

#include "systems/reference/accuracy_study.hpp"

namespace plume::cli {

// Draws the diagram as a PNG into `png` (written as gnuplot finishes). Throws OutputError
// when gnuplot cannot be started or fails.
void plot_work_precision(const std::filesystem::path& png, const StudyPlan& plan, const StudyResult& result);

}  // namespace plume::cli
