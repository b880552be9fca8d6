#pragma once
// What `plume accuracy` prints and writes from a study: the table of runs, one
// "order <problem> <method> <slope>" line per problem and method, Plume's and Odeint's
// runs side by side, and the CSV
//   problem,method,dt,tol,steps,rejected,f_evals,error,seconds,stable
// (tol empty for fixed-step runs; numbers in the shortest form that reads back exactly).
#include <cstdio>
#include <string>

#include "systems/reference/accuracy_study.hpp"

namespace plume::cli {

void print_run_table(std::FILE* out, const StudyResult& result);
void print_fitted_orders(std::FILE* out, const StudyPlan& plan, const StudyResult& result);
// One line per Odeint run whose Plume counterpart ran on the same problem and step or
// tolerance; nothing when the study has no such pair.
void print_peer_lines(std::FILE* out, const StudyPlan& plan, const StudyResult& result);
// For the implicit methods (implicit_euler, bdf2), on each problem with an energy, one line
// per step: "energy <problem> <method> dt <dt> kept <E/E_exact>", the numerical damping.
void print_energy_lines(std::FILE* out, const StudyPlan& plan, const StudyResult& result);
void print_skipped(std::FILE* out, const StudyResult& result);
std::string study_csv(const StudyResult& result);

}  // namespace plume::cli
