#pragma once
// The bridge between a scene and the logic layer for the tower domain
// (assets/domains/tower.pddl): the scene's objects and initial facts as a logic::Problem, and a
// symbolic state read back as the geometric Structure level 1 optimizes.

#include <memory>
#include <vector>

#include "lgp/levels/structure.hpp"
#include "lgp/logic/problem.hpp"
#include "lgp/logic/state.hpp"

namespace lgp::levels {

/// The logic problem of a scene: every table, board, cylinder, block and cup is an object of its
/// kind (type names `table`, `board`, `cylinder`, `block`, `cup`); levels lvl0 .. lvlN (N the
/// number of objects) with (next lvlI lvlI+1); (supports T O) for each object's `on`;
/// (build-site B) and (depth B lvl0) for the build table; (free P) for every cylinder and block
/// nothing rests on. Throws lgp::InputError (field "domain") when the domain lacks a type or
/// predicate this needs, or (field "objects") when a scene name clashes with a level name.
logic::Problem towerProblem(const scene::Scene& scene, std::shared_ptr<const logic::Domain> domain);

/// Maps every scene body (Structure numbering: tables, then objects) to its logic object.
std::vector<logic::ObjectId> bodyObjects(const scene::Scene& scene, const logic::Problem& problem);

/// The structure a symbolic state defines: (supports X Y) facts give Y's supporters (in the
/// state's canonical order, which fixes the first one), (movable Y) marks Y placed.
Structure structureFromState(const scene::Scene& scene, const logic::Problem& problem,
                             const logic::State& state);

}  // namespace lgp::levels
