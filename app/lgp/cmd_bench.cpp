// `lgp bench <benchmark>`: the group of benchmarks; each one lives in its own cmd_bench_*.cpp.
#include "bench.hpp"

namespace lgp::app {

void registerBenchCommand(CLI::App& app, Runner& run) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Benchmarks: time the engine's solvers, side by side with reference solvers");
  bench->require_subcommand(1);
  registerBenchNlp(*bench, run);
  registerBenchEndspace(*bench, run);
}

}  // namespace lgp::app
