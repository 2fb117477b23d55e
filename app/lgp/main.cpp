// `lgp`: command-line front end of the LGP Workbench engine.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "lgp/core/error.hpp"
#include "lgp/core/memory.hpp"

int main(int argc, char** argv) {
  lgp::keepFreedMemory();  // level-1 solves reuse their buffers instead of faulting them in anew
  CLI::App app{"lgp: Logic-Geometric Programming planner (Toussaint, IJCAI 2015)", "lgp"};
  app.require_subcommand(1);
  lgp::app::Runner run;
  lgp::app::registerCheckCommand(app, run);
  lgp::app::registerGenCommand(app, run);
  lgp::app::registerBenchCommand(app, run);
  lgp::app::registerPlanCommand(app, run);
  lgp::app::registerVerifyCommand(app, run);
  lgp::app::registerSoakCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (!run) {
    std::cerr << "lgp: no command given (try --help)\n";
    return 2;
  }
  try {
    return run();
  } catch (const lgp::InputError& e) {
    std::cerr << "lgp: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "lgp: internal error: " << e.what() << "\n";
    return 3;
  }
}
