#pragma once
// Levels 2 and 3 test inputs: a shipped scene, its logic problem, an action sequence and its
// level-1 end configuration (motion_test.cpp, motion_record_test.cpp).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/levels/motion.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/ground_action.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::levels::motion_fixtures {

inline std::string shipped(const std::string& name) {
  return std::string(LGP_SOURCE_DIR) + "/assets/scenes/" + name + ".yaml";
}

// A scene, its logic problem, an action sequence and its level-1 end configuration.
struct Planned {
  scene::Scene scene;
  std::shared_ptr<const logic::Domain> domain;
  std::unique_ptr<logic::Problem> problem;
  std::vector<logic::GroundAction> actions;
  EndSpaceResult level1;
  std::vector<Manipulation> manips;
};

// The actions `texts` on the scene file at `path`, level 1 solved.
inline std::unique_ptr<Planned> planFile(const std::string& path,
                                         const std::vector<std::string>& texts) {
  auto p = std::make_unique<Planned>();
  p->scene = scene::loadScene(path);
  p->domain = std::make_shared<const logic::Domain>(logic::loadDomain(p->scene.domain));
  p->problem = std::make_unique<logic::Problem>(towerProblem(p->scene, p->domain));
  logic::State s = p->problem->initialState();
  for (const std::string& t : texts) {
    p->actions.push_back(logic::parseGroundAction(*p->problem, t));
    s = logic::apply(*p->problem, p->actions.back(), s);
  }
  Rng rng(1);
  p->level1 = solveEndSpace(p->scene, structureFromState(p->scene, *p->problem, s),
                            defaultEndSpaceSolverOptions(), rng);
  EXPECT_TRUE(p->level1.feasible);
  p->manips = manipulations(p->scene, *p->problem, p->actions);
  return p;
}

// The same on a shipped scene (assets/scenes/NAME.yaml).
inline std::unique_ptr<Planned> plan(const std::string& sceneName,
                                     const std::vector<std::string>& texts) {
  return planFile(shipped(sceneName), texts);
}

inline const std::vector<std::string> kTower3 = {
    "(place-pillar-on-table cyl2 table build_table lvl0 lvl1)",
    "(place-board-on-1 board1 table cyl2 lvl1 lvl2)",
    "(place-pillar-on-board cyl1 table board1 lvl2 lvl3)",
};

}  // namespace lgp::levels::motion_fixtures
