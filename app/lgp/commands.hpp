#pragma once
// Subcommands of `lgp`. Each registers itself on the CLI11 app and, when selected, sets `run`
// to the function that does the work and returns the exit code (docs/architecture.md, Errors):
// 0 success, 1 ran but found nothing feasible / a checked target missed / the plan falls, 2 bad
// input or usage.

#include <CLI/CLI.hpp>
#include <functional>

namespace lgp::app {

using Runner = std::function<int()>;

void registerCheckCommand(CLI::App& app, Runner& run);   // lgp check SCENE.yaml
void registerGenCommand(CLI::App& app, Runner& run);     // lgp gen --objects N --seed S -o F
void registerBenchCommand(CLI::App& app, Runner& run);   // lgp bench nlp|...
void registerPlanCommand(CLI::App& app, Runner& run);    // lgp plan SCENE.yaml [--json F]
void registerVerifyCommand(CLI::App& app, Runner& run);  // lgp verify PLAN.json [--json F]
void registerSoakCommand(CLI::App& app, Runner& run);    // lgp soak --problems N --seed S

}  // namespace lgp::app
