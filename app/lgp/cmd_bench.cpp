// `lgp bench <benchmark>`: the group of benchmarks; each one lives in its own cmd_bench_*.cpp.
#include <cstdio>
#include <fstream>
#include <string>

#include "bench.hpp"

namespace lgp::app {

void registerBenchCommand(CLI::App& app, Runner& run) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks: time the engine's solvers, side by side with reference solvers");
  bench->require_subcommand(1);
  registerBenchNlp(*bench, run);
  registerBenchEndspace(*bench, run);
  registerBenchRollout(*bench, run);
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "";
}

std::string benchTime(double s) {
  char b[32];
  if (s < 1e-3)
    std::snprintf(b, sizeof b, "%.1f us", s * 1e6);
  else
    std::snprintf(b, sizeof b, "%.2f ms", s * 1e3);
  return b;
}

}  // namespace lgp::app
