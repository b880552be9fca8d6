// End-to-end checks of `plume accuracy`: the orders it fits against theory, the CSV's
// columns, Plume and Odeint side by side, user tableaux good and bad, the diagram, and the
// exit statuses of bad usage.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

namespace fs = std::filesystem;

using testing_support::lines_of;
using testing_support::read_file;
using testing_support::ProgramRun;

std::vector<std::string> words_of(const std::string& line, char separator = ' ') {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; std::getline(in, word, separator);) {
    if (!word.empty() || separator != ' ') words.push_back(word);
  }
  return words;
}

// The fitted slope of each "order <problem> <method> <slope> [conditions <p>[(<q>)]]" line,
// by "problem method".
std::map<std::string, std::string> orders_of(const std::string& out) {
  std::map<std::string, std::string> orders;
  for (const std::string& line : lines_of(out)) {
    const std::vector<std::string> w = words_of(line);
    if ((w.size() == 4 || w.size() == 6) && w[0] == "order") orders[w[1] + " " + w[2]] = w[3];
  }
  return orders;
}

// The order conditions' verdict on each tableau's order lines, by "problem method".
std::map<std::string, std::string> conditions_of(const std::string& out) {
  std::map<std::string, std::string> conditions;
  for (const std::string& line : lines_of(out)) {
    const std::vector<std::string> w = words_of(line);
    if (w.size() == 6 && w[0] == "order" && w[4] == "conditions") conditions[w[1] + " " + w[2]] = w[5];
  }
  return conditions;
}

using AccuracyCli = testing_support::PlumeProgram;

TEST_F(AccuracyCli, ByDefaultStudiesEveryProblemAndMethodAndFitsTheirOrders) {
  const ProgramRun run = plume("accuracy --repeats 1");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("problem       method                    dt     tol    steps rejected   f_evals      error"),
            std::string::npos);
  const std::map<std::string, std::string> orders = orders_of(run.out);
  // Six problems times sixteen methods, less the symplectic pair on the two first-order problems.
  EXPECT_EQ(orders.size(), 6u * 16u - 4u);
  // On the smooth, non-stiff problems the default steps are asymptotic.
  const std::map<std::string, double> theory = {
      {"euler", 1},  {"midpoint", 2}, {"heun", 2}, {"ralston", 2},          {"kutta3", 3},
      {"rk4", 4},    {"rk38", 4},     {"dopri5", 5}, {"symplectic_euler", 2}, {"verlet", 2}};
  for (const auto& [method, order] : theory) {
    // Symplectic Euler counts as second order here: it is Verlet seen through an O(h) change
    // of coordinates, and after a whole revolution the change and its inverse cancel.
    EXPECT_NEAR(std::stod(orders.at("circle " + method)), order, 0.15) << method;
  }
  EXPECT_NEAR(std::stod(orders.at("projectile euler")), 1.0, 0.15);
  EXPECT_NEAR(std::stod(orders.at("projectile rk4")), 4.0, 0.15);
  EXPECT_NEAR(std::stod(orders.at("stiff_pair implicit_euler")), 1.0, 0.15);
  EXPECT_NEAR(std::stod(orders.at("circle bdf2")), 2.0, 0.15);
  // The implicit methods' numerical damping: one line per problem with an energy and step.
  EXPECT_NE(run.out.find("energy circle        bdf2           dt 0.099733 kept 0.98"), std::string::npos) << run.out;
  EXPECT_EQ(orders.at("stiff_pair euler"), "n/a") << "blows up at every default step but the last";
  EXPECT_NE(run.out.find("skipped decay verlet: needs a second-order system\n"), std::string::npos);
}

TEST_F(AccuracyCli, CsvHasTheDocumentedColumnsAndOneRowPerRun) {
  const ProgramRun run = plume("accuracy --problem kepler,decay --method rk4,bs32 --dt 0.01,0.005 --tol 1e-4,1e-6,1e-8 "
                        "--repeats 1 --csv '" + work("a.csv") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::vector<std::string> lines = lines_of(read_file(work("a.csv")));
  ASSERT_EQ(lines.size(), 1u + 2u * (2u + 3u));
  EXPECT_EQ(lines[0], "problem,method,dt,tol,steps,rejected,f_evals,error,seconds,stable");
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = words_of(lines[i], ',');
    ASSERT_EQ(f.size(), 10u) << lines[i];
    EXPECT_TRUE(f[0] == "kepler" || f[0] == "decay") << lines[i];
    const double dt = std::stod(f[2]);
    const std::size_t steps = std::stoul(f[4]);
    const double t_end = f[0] == "kepler" ? 2 * M_PI : 1.0;
    EXPECT_NEAR(dt * static_cast<double>(steps), t_end, 1e-12) << lines[i];
    if (f[1] == "rk4") {
      EXPECT_EQ(f[3], "");
      EXPECT_EQ(std::stoul(f[6]), 4 * steps) << "four evaluations a step";
      EXPECT_EQ(f[5], "0");
      EXPECT_LT(std::stod(f[7]), 1e-4);
    } else {
      EXPECT_GT(std::stod(f[3]), 0.0);
      EXPECT_GE(std::stoul(f[6]), 3 * steps) << "three new stages a step (FSAL)";
    }
    EXPECT_GT(std::stod(f[8]), 0.0);
    EXPECT_EQ(f[9], "true");
  }
  EXPECT_EQ(work_files(), std::vector<std::string>{"a.csv"});
}

TEST_F(AccuracyCli, PutsPlumeAndOdeintOnTheSameLines) {
  const ProgramRun run = plume("accuracy --problem kepler --method rk4,odeint_rk4,dopri54,odeint_dopri5 --dt 0.01 "
                        "--tol 1e-8 --repeats 1");
  ASSERT_EQ(run.status, 0) << run.err;
  std::vector<std::vector<std::string>> peers;
  for (const std::string& line : lines_of(run.out)) {
    if (line.rfind("peer ", 0) == 0) peers.push_back(words_of(line));
  }
  ASSERT_EQ(peers.size(), 2u) << run.out;
  // peer kepler dt 0.0099... rk4 error E in T s | odeint_rk4 error E in T s | ...
  EXPECT_EQ(peers[0][1], "kepler");
  EXPECT_EQ(peers[0][4], "rk4");
  EXPECT_EQ(peers[0][11], "odeint_rk4");
  EXPECT_EQ(peers[0][6], peers[0][13]) << "the same classic RK4 gives the same error";
  EXPECT_EQ(peers[1][2], "tol");
  EXPECT_EQ(peers[1][4], "dopri54");
  const double ours = std::stod(peers[1][6]);
  const auto bar = std::find(peers[1].begin(), peers[1].end(), "odeint_dopri5");
  ASSERT_NE(bar, peers[1].end());
  const double theirs = std::stod(*(bar + 2));
  EXPECT_LT(ours, 1e-5);
  EXPECT_LT(theirs, 1e-5);
  EXPECT_LT(std::abs(std::log10(ours / theirs)), 1.0) << "the same pair at the same tolerance";
}

TEST_F(AccuracyCli, RunsAUserTableauAndItsEmbeddedPair) {
  // Heun's third-order method with an embedded Euler-like second row of weights.
  write("heun3.json", R"({"name": "heun3",
    "c": [0, 0.3333333333333333, 0.6666666666666666],
    "a": [[0, 0, 0], [0.3333333333333333, 0, 0], [0, 0.6666666666666666, 0]],
    "b": [0.25, 0, 0.75],
    "b_hat": [0, 0.5, 0.5]})");
  const ProgramRun run = plume("accuracy --problem circle,projectile --method heun3,heun3_adaptive --tableau '" +
                        work("heun3.json") + "' --dt 0.02,0.01,0.005 --tol 1e-5,1e-7 --repeats 1");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::map<std::string, std::string> orders = orders_of(run.out);
  EXPECT_NEAR(std::stod(orders.at("circle heun3")), 3.0, 0.15);
  EXPECT_NEAR(std::stod(orders.at("projectile heun3")), 3.0, 0.15);
  EXPECT_EQ(orders.count("circle heun3_adaptive"), 1u);
  // Beside the slopes, the order the coefficients satisfy: Heun's 3, its embedded row 2
  // (b_hat . c^2 = 5/18, not 1/3).
  const std::map<std::string, std::string> conditions = conditions_of(run.out);
  EXPECT_EQ(conditions.at("circle heun3"), "3(2)");
  EXPECT_EQ(conditions.at("circle heun3_adaptive"), "3(2)");
}

TEST_F(AccuracyCli, PrintsTheOrderConditionsOfEveryTableauBesideItsSlope) {
  const ProgramRun run = plume("accuracy --problem circle --method rk4,heun,kutta3,rk38,dopri5,dopri54 --dt 0.02,0.01 "
                               "--tol 1e-5,1e-7 --repeats 1");
  ASSERT_EQ(run.status, 0) << run.err;
  const std::map<std::string, std::string> conditions = conditions_of(run.out);
  EXPECT_EQ(conditions.at("circle heun"), "2");
  EXPECT_EQ(conditions.at("circle kutta3"), "3");
  EXPECT_EQ(conditions.at("circle rk38"), "4");
  EXPECT_EQ(conditions.at("circle dopri5"), "5(4)");
  EXPECT_EQ(conditions.at("circle dopri54"), "5(4)");
  // Plume's own hand-written rk4 step is not a tableau in the study: nothing to print.
  EXPECT_EQ(conditions.count("circle rk4"), 0u);
}

TEST_F(AccuracyCli, FindsTheOrderOfATableauFromAFile) {
  const struct {
    const char* name;
    const char* json;
    const char* conditions;
  } cases[] = {
      {"euler1", R"({"name": "euler1", "c": [0], "a": [[0]], "b": [1]})", "1"},
      {"midpoint2", R"({"name": "midpoint2", "c": [0, 0.5], "a": [[0, 0], [0.5, 0]], "b": [0, 1]})", "2"},
      {"classic4", R"({"name": "classic4", "c": [0, 0.5, 0.5, 1],
        "a": [[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0]],
        "b": [0.16666666666666666, 0.3333333333333333, 0.3333333333333333, 0.16666666666666666]})", "4"},
      // Classic RK4 with the end stages' weights traded for the middle ones': they still sum
      // to 1 and sum b c = 1/2 still holds, but sum b c^2 = 5/12, not 1/3: second order.
      {"broken4", R"({"name": "broken4", "c": [0, 0.5, 0.5, 1],
        "a": [[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.5, 0, 0], [0, 0, 1, 0]],
        "b": [0.3333333333333333, 0.16666666666666666, 0.16666666666666666, 0.3333333333333333]})", "2"},
  };
  for (const auto& c : cases) {
    write(std::string(c.name) + ".json", c.json);
    const ProgramRun run = plume("accuracy --problem circle --method " + std::string(c.name) + " --tableau '" +
                                 work(std::string(c.name) + ".json") + "' --dt 0.02,0.01 --repeats 1");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(conditions_of(run.out).at(std::string("circle ") + c.name), c.conditions) << run.out;
  }
}

TEST_F(AccuracyCli, RejectsAMalformedTableauWithItsPath) {
  write("bad.json", R"({"name": "bad", "c": [0, 1], "a": [[0, 1], [1, 0]], "b": [0.5, 0.5]})");
  const ProgramRun run = plume("accuracy --tableau '" + work("bad.json") + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "plume: " + work("bad.json") +
                         ": /a/0/1: A must be strictly lower-triangular (an explicit stage uses only earlier stages): "
                         "expected 0 on and above the diagonal, got 1\n");
  EXPECT_EQ(run.out, "");
  write("clash.json", R"({"name": "rk4", "c": [0], "a": [[0]], "b": [1]})");
  const ProgramRun clash = plume("accuracy --tableau '" + work("clash.json") + "'");
  EXPECT_EQ(clash.status, 2);
  EXPECT_NE(clash.err.find("already exists"), std::string::npos) << clash.err;
}

TEST_F(AccuracyCli, BadUsageIsExitStatusTwoWithOneLine) {
  const std::map<std::string, std::string> cases = {
      {"accuracy --method rk5", "plume: unknown method \"rk5\" (did you mean \"rk4\"?)"},
      {"accuracy --problem keplr", "plume: unknown problem \"keplr\" (did you mean \"kepler\"?)"},
      {"accuracy --dt 0.1,-1", "plume: --dt: expected a positive number, got \"-1\""},
      {"accuracy --tol 1e-3,,1e-5", "plume: --tol: expected a comma-separated list, got \"1e-3,,1e-5\""},
      {"accuracy --t-end nan", "plume: --t-end: expected a positive number, got \"nan\""},
      {"accuracy --repeats 0", "plume: --repeats: expected a whole number from 1 to 1000, got \"0\""},
      {"accuracy --mehtod rk4", "plume: unknown option \"--mehtod\" (did you mean \"--method\"?)"},
      {"accuracy --csv", "plume: --csv needs a value"},
      {"accuracy kepler", "plume: accuracy takes no file argument, got \"kepler\""},
      {"accuracy --problem decay --dt 1e-300", "plume: --dt 1e-300 on decay would take 1e+300 steps (at most 1e+08)"},
  };
  for (const auto& [args, message] : cases) {
    const ProgramRun run = plume(args);
    EXPECT_EQ(run.status, 2) << args;
    EXPECT_EQ(run.err.rfind(message, 0), 0u) << args << ": " << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << args;
    EXPECT_EQ(run.out, "") << args;
  }
}

TEST_F(AccuracyCli, HelpDescribesTheCommand) {
  const ProgramRun run = plume("accuracy --help");
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("plume accuracy [--problem NAME|all] [--method NAME|all]"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("problem,method,dt,tol,steps,rejected,f_evals,error,seconds,stable"), std::string::npos);
}

TEST_F(AccuracyCli, PlotsTheWorkPrecisionDiagram) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const ProgramRun run = plume("accuracy --problem decay,circle --method euler,rk4,dopri54 --repeats 1 --plot '" +
                        work("wp.png") + "'");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(work_files(), std::vector<std::string>{"wp.png"});  // no script or temporary left behind
  EXPECT_EQ(read_file(work("wp.png")).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

TEST_F(AccuracyCli, AMissingGnuplotIsAClearErrorBeforeAnyWork) {
  const ProgramRun run = plume("accuracy --plot '" + work("wp.png") + "'", "PATH=/nonexistent");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err,
            "plume: --plot needs the gnuplot program, which is not on PATH (on Debian: apt-get install gnuplot-nox)\n");
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(work_files().empty());
}

TEST_F(AccuracyCli, AnUnwritableCsvFailsBeforeAnyWork) {
  const ProgramRun run = plume("accuracy --csv '" + work("missing/a.csv") + "'");
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.err, "plume: cannot write \"" + work("missing/a.csv") + "\": No such file or directory\n");
  EXPECT_EQ(run.out, "");
}

}  // namespace
}  // namespace plume
