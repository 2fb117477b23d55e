// `lgp`: command-line front end of the LGP Workbench engine.
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "../cli_common.hpp"
#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/memory.hpp"
#include "lgp/core/signals.hpp"

namespace {

// The words before the first option name a chain of subcommands ("bench quality"). When one of
// them is not a subcommand of the one before, the message names it and the known ones (CLI11
// itself answers only "A subcommand is required"). Nothing when the chain is fine.
std::optional<std::string> unknownSubcommand(CLI::App& app, int argc, char** argv) {
  CLI::App* command = &app;
  std::string path = "lgp";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return std::nullopt;  // options: CLI11 judges them
    const std::vector<CLI::App*> subs = command->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty()) return std::nullopt;  // a command's own arguments (a scene file, ...)
    CLI::App* next = nullptr;
    for (CLI::App* s : subs)
      if (s->check_name(word)) next = s;
    if (!next) {
      std::string known;
      for (const CLI::App* s : subs) known += (known.empty() ? "" : ", ") + s->get_name();
      return path + ": unknown command '" + word + "'; the commands are " + known + " (try " +
             path + " --help)";
    }
    command = next;
    path += " " + word;
  }
  return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
  lgp::keepFreedMemory();  // level-1 solves reuse their buffers instead of faulting them in anew
  // SIGINT/SIGTERM leave no temporary file (lgp plan stops gracefully on the first one).
  lgp::signals::installTerminationHandlers();
  CLI::App app{"lgp: Logic-Geometric Programming planner (Toussaint, IJCAI 2015)", "lgp"};
  app.require_subcommand(1);
  lgp::app::Runner run;
  lgp::app::registerCheckCommand(app, run);
  lgp::app::registerGenCommand(app, run);
  lgp::app::registerBenchCommand(app, run);
  lgp::app::registerPlanCommand(app, run);
  lgp::app::registerVerifyCommand(app, run);
  lgp::app::registerSoakCommand(app, run);
  if (const std::optional<std::string> unknown = unknownSubcommand(app, argc, argv)) {
    std::cerr << *unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    // CLI11's own message, in the tool's one error format.
    std::cerr << "lgp: error: " << e.what() << " (try --help)\n";
    return 2;
  }
  if (!run) {
    std::cerr << "lgp: no command given (try --help)\n";
    return 2;
  }
  try {
    lgp::app::rejectEmptyValues(app);
    return run();
  } catch (const lgp::InputError& e) {
    std::cerr << "lgp: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lgp: internal error: " << e.what() << "\n";
    return 3;
  }
}
