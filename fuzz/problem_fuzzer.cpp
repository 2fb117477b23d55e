// libFuzzer target: the PDDL problem reader (parseProblem) against a fixed domain, the shipped
// tower domain's declarations, with the generated problem's initial state then built. Any
// exception other than lgp::InputError, and any crash or sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/problem.hpp"

namespace {

// The types, constants and predicates of a small typed domain with every construct the
// problem reader resolves against (a hierarchy, a constant, arities 0..3).
constexpr const char* kDomain = R"((define (domain fuzz)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types block cylinder board - movable  movable table - thing  level)
  (:constants floor - table)
  (:predicates (free ?x - thing) (on ?x - movable ?y - thing) (depth ?x - thing ?l - level)
               (next ?a - level ?b - level) (between ?a - thing ?b - thing ?c - thing) (done))
  (:action put :parameters (?x - movable ?y - thing)
    :precondition (and (free ?x) (free ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (not (free ?y)))))
)";

const std::shared_ptr<const lgp::logic::Domain>& domain() {
  static const auto d =
      std::make_shared<const lgp::logic::Domain>(lgp::logic::parseDomain(kDomain, "fuzz.pddl"));
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const lgp::logic::Problem p = lgp::logic::parseProblem(text, "fuzz-problem.pddl", domain());
    (void)p.initialState();
  } catch (const lgp::InputError&) {
  }
  return 0;
}
