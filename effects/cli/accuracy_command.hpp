#pragma once
#include <cstdio>

#include "effects/cli/accuracy_arguments.hpp"

namespace plume::cli {

// `plume accuracy`: runs the accuracy study the options ask for and reports on stdout;
// writes the CSV and the work-precision diagram when asked. Throws UsageError for an
// unknown method, SceneError for a bad tableau file and OutputError when an output cannot
// be written (gnuplot missing included), each before any run.
void accuracy(const AccuracyOptions& options, std::FILE* out);

}  // namespace plume::cli
