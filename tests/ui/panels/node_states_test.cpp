#include "lgp/ui/node_states.hpp"

#include <gtest/gtest.h>

#include "lgp/logic/ground_action.hpp"
#include "lgp/planner/planner.hpp"
#include "lgp/scene/scene.hpp"

namespace lgp::ui {
namespace {

TEST(NodeStates, ReplaysEveryNodeAndMarksCachedTerminals) {
  scene::Scene s = scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower3.yaml");
  planner::Options o;
  o.search.threads = 1;
  o.search.rollouts = 16;
  planner::Planner p(s, o);
  p.start();
  const auto snap = p.waitFor(
      [](const planner::Snapshot& x) { return x.state == planner::RunState::kFinished; }, 60);
  ASSERT_EQ(snap->state, planner::RunState::kFinished);
  NodeStates states(p.problem());
  states.update(*snap);
  ASSERT_EQ(states.size(), static_cast<int>(snap->nodes.size()));
  // Each node's state is its parent's with its action applied.
  for (const planner::TreeNode& n : snap->nodes) {
    if (n.parent < 0) continue;
    const logic::GroundAction a = logic::parseGroundAction(p.problem(), n.action);
    EXPECT_EQ(states.state(n.id), logic::apply(p.problem(), a, states.state(n.parent))) << n.id;
    // ... and the snapshot's structured action is the one its text names.
    EXPECT_EQ(n.groundAction, a) << n.id;
    EXPECT_EQ(states.state(n.id).hash(), n.stateHash) << n.id;
  }
  // tower3's 16 iterations reach 5 distinct final states with 11 cache hits; in the tree, the
  // terminal nodes that share a final state are the transpositions the cache served.
  int cached = 0, terminal = 0;
  for (const planner::TreeNode& n : snap->nodes) {
    terminal += n.terminal;
    cached += states.cached(n);
  }
  EXPECT_GT(terminal, 0);
  EXPECT_GT(cached, 0);
  EXPECT_LT(cached, terminal);
  // The best candidate's sequence passes through its tree node: the node's state is the state
  // after the first `depth` actions of the sequence.
  const search::Candidate& best = snap->candidates.front().candidate;
  logic::State st = p.problem().initialState();
  for (int k = 0; k < snap->nodes[best.node].depth; ++k)
    st = logic::apply(p.problem(), best.actions[k], st);
  EXPECT_EQ(states.state(best.node), st);
  EXPECT_EQ(pathTo(*snap, best.node).front(), 0);
  EXPECT_EQ(static_cast<int>(pathTo(*snap, best.node).size()), snap->nodes[best.node].depth + 1);
  EXPECT_TRUE(pathTo(*snap, 10000).empty());
}

}  // namespace
}  // namespace lgp::ui
