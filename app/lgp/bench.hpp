#pragma once
// `lgp bench ...`: cmd_bench.cpp creates the group; each benchmark registers itself from its
// own file (cmd_bench_nlp.cpp: `lgp bench nlp`; later `lgp bench endspace`, ...).

#include "commands.hpp"

namespace lgp::app {

void registerBenchNlp(CLI::App& bench, Runner& run);  // lgp bench nlp
void registerBenchEndspace(CLI::App& bench, Runner& run);  // lgp bench endspace

}  // namespace lgp::app
