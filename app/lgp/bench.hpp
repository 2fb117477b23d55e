#pragma once
// `lgp bench ...`: cmd_bench.cpp creates the group; each benchmark registers itself from its
// own file (cmd_bench_nlp.cpp: `lgp bench nlp`, cmd_bench_endspace.cpp: `lgp bench endspace`,
// cmd_bench_rollout.cpp: `lgp bench rollout`).

#include <string>

#include "commands.hpp"

namespace lgp::app {

void registerBenchNlp(CLI::App& bench, Runner& run);       // lgp bench nlp
void registerBenchEndspace(CLI::App& bench, Runner& run);  // lgp bench endspace
void registerBenchRollout(CLI::App& bench, Runner& run);   // lgp bench rollout

/// The CPU's model name from /proc/cpuinfo ("" where there is none), for benchmark headers.
std::string cpuModel();
/// A duration for a table: "12.3 us" below a millisecond, else "4.56 ms".
std::string benchTime(double seconds);

}  // namespace lgp::app
