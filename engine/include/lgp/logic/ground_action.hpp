#pragma once
// Ground actions: an action schema with every parameter bound to an object, its successor
// state, and its text form "(place-board-on-2 board1 table_large cyl2 cyl3 l1 l2)" (all
// parameters, in the schema's order) used in plans, logs and for replaying a plan.

#include <array>
#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

#include "lgp/logic/atom.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::logic {

struct GroundAction {
  std::uint16_t action = 0;                     // index into Domain::actions()
  std::array<ObjectId, kMaxParameters> args{};  // args[i] binds parameter i; the rest are 0
  friend auto operator<=>(const GroundAction&, const GroundAction&) = default;
};

/// True if the arguments have the parameters' types and the precondition holds in `state`.
bool isApplicable(const Problem& problem, const State& state, const GroundAction& a);

/// The successor: delete effects removed, then add effects inserted (an atom both deleted and
/// added holds afterwards). `a` must be applicable (not checked: use isApplicable for input).
State apply(const Problem& problem, const GroundAction& a, const State& state);
/// The same into `out` (reusing its storage; `out` must not be `state`): the rollout form.
void apply(const Problem& problem, const GroundAction& a, const State& state, State& out);

/// "(place-board-on-2 board1 table_large cyl2 cyl3 l1 l2)".
std::string toString(const Problem& problem, const GroundAction& a);

/// Parses the text form back (case-insensitive). `source` and `line` locate the text in a plan
/// file for messages. Throws InputError (field "action") for a syntax error, an unknown action
/// or object, a wrong number of arguments or an argument of the wrong type. It does not check
/// applicability: replaying a plan calls isApplicable on each step's state.
GroundAction parseGroundAction(const Problem& problem, std::string_view text,
                               const std::string& source = "", int line = 0);

}  // namespace lgp::logic
