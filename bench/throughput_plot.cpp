// plume_throughput_plot BENCH.json OUT.png: draws W1/euler throughput (particles stepped
// per second) against the pool size N from a plume_bench JSON report
// (--benchmark_out=BENCH.json), with gnuplot. Where the report holds repetitions, the
// median aggregate is used, else each run.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>

namespace {

constexpr const char* kPrefix = "W1/euler/";

// N -> particles per second, from the median aggregates if any, else from the runs.
std::map<long, double> euler_throughput(const nlohmann::json& report) {
  std::map<long, double> medians, runs;
  for (const auto& b : report.at("benchmarks")) {
    const std::string name = b.at("run_name").get<std::string>();
    if (name.rfind(kPrefix, 0) != 0 || !b.contains("items_per_second")) continue;
    const long n = std::stol(name.substr(std::string(kPrefix).size()));
    const double rate = b.at("items_per_second").get<double>();
    if (b.value("run_type", "") == "aggregate") {
      if (b.value("aggregate_name", "") == "median") medians[n] = rate;
    } else {
      runs[n] = rate;
    }
  }
  return medians.empty() ? runs : medians;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: plume_throughput_plot BENCH.json OUT.png\n";
    return 2;
  }
  nlohmann::json report;
  try {
    std::ifstream in(argv[1]);
    if (!in) throw std::runtime_error("cannot open it");
    report = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::cerr << "plume_throughput_plot: " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  const std::map<long, double> points = euler_throughput(report);
  if (points.empty()) {
    std::cerr << "plume_throughput_plot: " << argv[1] << " has no " << kPrefix << "N results\n";
    return 1;
  }
  const std::string script = std::string(argv[2]) + ".gp";
  {
    std::ofstream gp(script);
    gp << "$rate << EOD\n";
    for (const auto& [n, rate] : points) gp << n << " " << rate / 1e6 << "\n";
    gp << "EOD\n"
       << "set terminal pngcairo noenhanced size 640,400 font 'sans,10'\n"
       << "set output '" << argv[2] << "'\n"
       << "set logscale x\nset grid\nset yrange [0:*]\n"
       << "set xlabel 'particles N'\nset ylabel 'million particles stepped per second'\n"
       << "set title 'W1/euler/N: throughput against pool size'\n"
       << "plot $rate using 1:2 with linespoints lw 2 pt 7 notitle\n";
  }
  const int status = std::system(("gnuplot '" + script + "'").c_str());
  std::remove(script.c_str());
  if (status != 0) {
    std::cerr << "plume_throughput_plot: gnuplot failed (is gnuplot installed?)\n";
    return 1;
  }
  return 0;
}
