#pragma once
// What both command-line tools (`lgp`, `lgp-workbench`) check of their flags beyond CLI11's
// own parsing: a flag given with an empty value ("--json ''", "--name ''") is refused, never
// read as absent.

#include <CLI/CLI.hpp>
#include <string>

#include "lgp/core/error.hpp"

namespace lgp::app {

/// Throws InputError naming the first option of `app` and of the subcommands that were parsed
/// that was given with an empty value.
inline void rejectEmptyValues(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options()) {
    if (o->count() == 0 || o->get_expected_min() == 0) continue;  // absent, or a flag
    for (const std::string& v : o->results())
      if (v.empty())
        throw InputError(o->get_name(), "an empty value was given; leave the flag out or give one");
  }
  for (const CLI::App* sub : app.get_subcommands()) rejectEmptyValues(*sub);
}

}  // namespace lgp::app
