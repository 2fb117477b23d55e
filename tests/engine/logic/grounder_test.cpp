#include "lgp/logic/grounder.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <unordered_set>

#include "lgp/core/error.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/levels/symbolic.hpp"
#include "lgp/scene/scene.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

using Strings = std::set<std::string>;

Strings applicableStrings(const Problem& p, const State& s) {
  return test::strings(p, ground(p, s));
}

State step(const Problem& p, const State& s, const std::string& action) {
  const GroundAction a = parseGroundAction(p, action);
  EXPECT_TRUE(isApplicable(p, s, a)) << action;
  return apply(p, a, s);
}

// table_large carries cyl1 cyl2 board1; build is the build site at l0; levels l0..l3.
TEST(Grounder, ThreeObjectTowerByHand) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  const State s0 = p.initialState();
  EXPECT_EQ(applicableStrings(p, s0),
            (Strings{"(place-pillar-on-table cyl1 table_large build l0 l1)",
                     "(place-pillar-on-table cyl2 table_large build l0 l1)"}));

  const State s1 = step(p, s0, "(place-pillar-on-table cyl1 table_large build l0 l1)");
  EXPECT_EQ(
      facts(p, s1),
      (std::vector<std::string>{
          "(supports table_large cyl2)", "(supports table_large board1)", "(supports build cyl1)",
          "(done cyl1)", "(movable cyl1)", "(free cyl1)", "(free cyl2)", "(build-site build)",
          "(depth build l0)", "(depth cyl1 l1)", "(next l0 l1)", "(next l1 l2)", "(next l2 l3)"}));
  EXPECT_EQ(applicableStrings(p, s1),
            (Strings{"(place-pillar-on-table cyl2 table_large build l0 l1)",
                     "(place-board-on-1 board1 table_large cyl1 l1 l2)"}));

  // Both pillars placed: the board goes on either one, or on both in either order.
  const State s2 = step(p, s1, "(place-pillar-on-table cyl2 table_large build l0 l1)");
  EXPECT_EQ(applicableStrings(p, s2),
            (Strings{"(place-board-on-1 board1 table_large cyl1 l1 l2)",
                     "(place-board-on-1 board1 table_large cyl2 l1 l2)",
                     "(place-board-on-2 board1 table_large cyl1 cyl2 l1 l2)",
                     "(place-board-on-2 board1 table_large cyl2 cyl1 l1 l2)"}));
  const State s3 = step(p, s2, "(place-board-on-2 board1 table_large cyl1 cyl2 l1 l2)");
  EXPECT_TRUE(applicableStrings(p, s3).empty());  // everything is placed

  // Board on cyl1 first: cyl2 may go to the table or onto the board (one level up).
  const State t2 = step(p, s1, "(place-board-on-1 board1 table_large cyl1 l1 l2)");
  EXPECT_EQ(applicableStrings(p, t2),
            (Strings{"(place-pillar-on-table cyl2 table_large build l0 l1)",
                     "(place-pillar-on-board cyl2 table_large board1 l2 l3)"}));
  const State t3 = step(p, t2, "(place-pillar-on-board cyl2 table_large board1 l2 l3)");
  EXPECT_TRUE(t3.holds(p.atom("depth", {"cyl2", "l3"})));
  EXPECT_TRUE(t3.holds(p.atom("supports", {"board1", "cyl2"})));
  EXPECT_FALSE(t3.holds(p.atom("free", {"cyl1"})));
  EXPECT_TRUE(applicableStrings(p, t3).empty());
}

TEST(Grounder, RunsOutOfLevels) {
  // Levels l0..l2 only: after board1 at l2 nothing can go one level higher.
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 3});
  State s = step(p, p.initialState(), "(place-pillar-on-table cyl1 table_large build l0 l1)");
  s = step(p, s, "(place-board-on-1 board1 table_large cyl1 l1 l2)");
  EXPECT_EQ(applicableStrings(p, s),
            (Strings{"(place-pillar-on-table cyl2 table_large build l0 l1)"}));
}

TEST(Grounder, CupGoesOnABoardOrAFreeBlockButNotACylinder) {
  const Problem p =
      test::makeTowerProblem({.cylinders = 1, .blocks = 1, .boards = 1, .cup = true, .levels = 5});
  State s = step(p, p.initialState(), "(place-pillar-on-table block1 table_large build l0 l1)");
  EXPECT_EQ(applicableStrings(p, s),
            (Strings{"(place-pillar-on-table cyl1 table_large build l0 l1)",
                     "(place-board-on-1 board1 table_large block1 l1 l2)",
                     "(place-cup-on-block cup table_large block1 l1 l2)"}));
  s = step(p, s, "(place-pillar-on-table cyl1 table_large build l0 l1)");
  const Strings withCylinder = applicableStrings(p, s);
  EXPECT_FALSE(withCylinder.count("(place-cup-on-block cup table_large cyl1 l1 l2)"));
  EXPECT_EQ(withCylinder.size(), 5u);  // board on 1 (x2), board on 2 (x2), cup on block1
  s = step(p, s, "(place-board-on-1 board1 table_large cyl1 l1 l2)");
  EXPECT_EQ(applicableStrings(p, s),
            (Strings{"(place-cup-on-block cup table_large block1 l1 l2)",
                     "(place-cup-on-board cup table_large board1 l2 l3)"}));
  // The cup on the block makes it not free.
  const State t = step(p, s, "(place-cup-on-block cup table_large block1 l1 l2)");
  EXPECT_FALSE(t.holds(p.atom("free", {"block1"})));
  EXPECT_TRUE(applicableStrings(p, t).empty());
}

// Objects that start on other objects, as scenes may have them (tower12: the cup on board3):
// table carries cyl1, cyl2, board1, board2; board1 carries the cup; cyl2 carries block1;
// board2 carries block2 and block3. build is the build site at l0.
Problem makeStackedProblem() {
  Problem p(test::towerDomain(), "stacked");
  p.addObject("table", "table");
  p.addObject("build", "table");
  for (const char* c : {"cyl1", "cyl2"}) p.addObject(c, "cylinder");
  for (const char* b : {"block1", "block2", "block3"}) p.addObject(b, "block");
  for (const char* b : {"board1", "board2"}) p.addObject(b, "board");
  p.addObject("cup", "cup");
  for (int i = 0; i < 10; ++i) p.addObject(test::numbered("l", i), "level");
  for (int i = 0; i + 1 < 10; ++i)
    p.addInit("next", {test::numbered("l", i), test::numbered("l", i + 1)});
  p.addInit("build-site", {"build"});
  p.addInit("depth", {"build", "l0"});
  for (const char* o : {"cyl1", "cyl2", "board1", "board2"}) p.addInit("supports", {"table", o});
  p.addInit("supports", {"board1", "cup"});
  p.addInit("supports", {"cyl2", "block1"});
  p.addInit("supports", {"board2", "block2"});
  p.addInit("supports", {"board2", "block3"});
  for (const char* q : {"cyl1", "block1", "block2", "block3"}) p.addInit("free", {q});
  return p;
}

// Whether some applicable action moves `object` (its first parameter is what it moves).
bool moves(const Problem& p, const State& s, const std::string& object) {
  const ObjectId o = *p.findObject(object);
  for (const GroundAction& a : ground(p, s)) {
    if (a.args[0] == o) return true;
  }
  return false;
}

TEST(Grounder, OnlyAClearObjectIsMoved) {
  const Problem p = makeStackedProblem();
  State s = p.initialState();
  // Nothing that carries something moves: not board1 (the cup), cyl2 (block1), board2 (two).
  EXPECT_EQ(applicableStrings(p, s),
            (Strings{"(place-pillar-on-table cyl1 table build l0 l1)",
                     "(place-pillar-on-table block1 cyl2 build l0 l1)",
                     "(place-pillar-on-table block2 board2 build l0 l1)",
                     "(place-pillar-on-table block3 board2 build l0 l1)"}));
  EXPECT_FALSE(
      isApplicable(p, s, parseGroundAction(p, "(place-pillar-on-table cyl2 table build l0 l1)")));

  s = step(p, s, "(place-pillar-on-table cyl1 table build l0 l1)");
  EXPECT_FALSE(moves(p, s, "board1"));  // the cup is still on it
  EXPECT_FALSE(
      isApplicable(p, s, parseGroundAction(p, "(place-board-on-1 board1 table cyl1 l1 l2)")));
  EXPECT_FALSE(moves(p, s, "board2"));
  EXPECT_TRUE(moves(p, s, "block2"));

  // The cup leaves board1 (onto block1, placed first): board1 becomes movable.
  s = step(p, s, "(place-pillar-on-table block1 cyl2 build l0 l1)");
  EXPECT_TRUE(moves(p, s, "cyl2"));  // block1 left it
  EXPECT_FALSE(moves(p, s, "board1"));
  s = step(p, s, "(place-cup-on-block cup board1 block1 l1 l2)");
  EXPECT_TRUE(moves(p, s, "board1"));
  EXPECT_TRUE(
      isApplicable(p, s, parseGroundAction(p, "(place-board-on-1 board1 table cyl1 l1 l2)")));

  // board2 carries two blocks: still stuck after one leaves, movable after both.
  s = step(p, s, "(place-pillar-on-table block2 board2 build l0 l1)");
  EXPECT_FALSE(moves(p, s, "board2"));
  s = step(p, s, "(place-pillar-on-table block3 board2 build l0 l1)");
  EXPECT_TRUE(moves(p, s, "board2"));
  EXPECT_TRUE(isApplicable(
      p, s, parseGroundAction(p, "(place-board-on-2 board2 table block2 block3 l1 l2)")));
  EXPECT_EQ(test::strings(p, ground(p, s)), test::strings(p, test::bruteForceGround(p, s)));
}

TEST(Grounder, APillarThatCarriedSomethingIsFreeOncePlaced) {
  // cyl2 starts under block1, so it is not free; once block1 is gone and cyl2 placed, a board
  // can go on it (placing a pillar makes it free: it was clear).
  const Problem p = makeStackedProblem();
  EXPECT_FALSE(p.initialState().holds(p.atom("free", {"cyl2"})));
  State s = step(p, p.initialState(), "(place-pillar-on-table block1 cyl2 build l0 l1)");
  s = step(p, s, "(place-pillar-on-table cyl2 table build l0 l1)");
  EXPECT_TRUE(s.holds(p.atom("free", {"cyl2"})));
  s = step(p, s, "(place-pillar-on-table cyl1 table build l0 l1)");
  s = step(p, s, "(place-pillar-on-table block2 board2 build l0 l1)");
  s = step(p, s, "(place-pillar-on-table block3 board2 build l0 l1)");
  const Strings got = applicableStrings(p, s);
  EXPECT_TRUE(got.count("(place-board-on-1 board2 table cyl2 l1 l2)"));
  EXPECT_TRUE(got.count("(place-board-on-2 board2 table cyl1 cyl2 l1 l2)"));
  // The board on two pillars of equal depth sits one level up and takes both pillars' freedom.
  s = step(p, s, "(place-board-on-2 board2 table cyl1 cyl2 l1 l2)");
  EXPECT_TRUE(s.holds(p.atom("depth", {"board2", "l2"})));
  EXPECT_FALSE(s.holds(p.atom("free", {"cyl1"})));
  EXPECT_FALSE(s.holds(p.atom("free", {"cyl2"})));
  EXPECT_FALSE(moves(p, s, "cyl2"));  // placed objects stay
}

// The reported case: in tower12 the cup starts on board3; no plan may move board3 from under it.
TEST(Grounder, Tower12Board3StaysUnderTheCupUntilTheCupLeaves) {
  const scene::Scene sc =
      scene::loadScene(std::string(LGP_SOURCE_DIR) + "/assets/scenes/tower12.yaml");
  const Problem p = levels::towerProblem(sc, test::towerDomain());
  State s = p.initialState();
  ASSERT_TRUE(s.holds(p.atom("supports", {"board3", "cup"})));
  Grounder g(p);
  std::vector<GroundAction> actions;
  Rng rng(12);
  // Random plays that never move the cup: board3 never becomes movable.
  for (int k = 0; k < 12; ++k) {
    g.applicable(s, actions);
    EXPECT_FALSE(moves(p, s, "board3")) << toString(p, s);
    std::erase_if(actions,
                  [&](const GroundAction& a) { return a.args[0] == *p.findObject("cup"); });
    if (actions.empty()) break;
    s = apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s);
  }
  s = step(p, p.initialState(), "(place-pillar-on-table block1 table build_table lvl0 lvl1)");
  EXPECT_FALSE(moves(p, s, "board3"));
  s = step(p, s, "(place-pillar-on-table cyl1 table build_table lvl0 lvl1)");
  EXPECT_FALSE(moves(p, s, "board3"));
  s = step(p, s, "(place-cup-on-block cup board3 block1 lvl1 lvl2)");
  EXPECT_TRUE(
      isApplicable(p, s, parseGroundAction(p, "(place-board-on-1 board3 table cyl1 lvl1 lvl2)")));
}

TEST(Grounder, ABoardOnTwoPillarsNeedsEqualDepths) {
  const Problem p = test::makeTowerProblem({.cylinders = 3, .boards = 2});
  State s = step(p, p.initialState(), "(place-pillar-on-table cyl1 table_large build l0 l1)");
  s = step(p, s, "(place-pillar-on-table cyl2 table_large build l0 l1)");
  s = step(p, s, "(place-board-on-1 board1 table_large cyl1 l1 l2)");
  s = step(p, s, "(place-pillar-on-board cyl3 table_large board1 l2 l3)");
  // cyl2 (depth l1) and cyl3 (l3) are free, but not at one depth: board2 goes on one of them.
  EXPECT_EQ(applicableStrings(p, s), (Strings{"(place-board-on-1 board2 table_large cyl2 l1 l2)",
                                              "(place-board-on-1 board2 table_large cyl3 l3 l4)"}));
  s = step(p, s, "(place-board-on-1 board2 table_large cyl3 l3 l4)");
  EXPECT_TRUE(s.holds(p.atom("depth", {"board2", "l4"})));
}

TEST(Grounder, SymmetricActionsAreDistinctButShareTheirSuccessor) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  State s = step(p, p.initialState(), "(place-pillar-on-table cyl1 table_large build l0 l1)");
  s = step(p, s, "(place-pillar-on-table cyl2 table_large build l0 l1)");
  const std::vector<GroundAction> actions = ground(p, s);
  ASSERT_EQ(actions.size(), 4u);
  // How the search dedupes children: by successor state.
  std::unordered_set<State> successors;
  for (const auto& a : actions) successors.insert(apply(p, a, s));
  EXPECT_EQ(successors.size(), 3u);
  const State a = step(p, s, "(place-board-on-2 board1 table_large cyl1 cyl2 l1 l2)");
  const State b = step(p, s, "(place-board-on-2 board1 table_large cyl2 cyl1 l1 l2)");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
}

TEST(Grounder, NegativePreconditionsAndEquality) {
  Problem p(loadDomain(test::dataPath("move-blocks.pddl")));
  for (const char* b : {"a", "b", "c"}) {
    p.addObject(b, "block");
    p.addInit("on", {b, "table"});
  }
  const State s0 = p.initialState();
  // (not (= ?b ?to)), (not (= ?from ?to)), (not (= ?to table)) leave the other two blocks.
  EXPECT_EQ(applicableStrings(p, s0),
            (Strings{"(move a table b)", "(move a table c)", "(move b table a)", "(move b table c)",
                     "(move c table a)", "(move c table b)"}));
  const State s1 = step(p, s0, "(move a table b)");
  // b is blocked now: it neither moves nor receives.
  EXPECT_EQ(applicableStrings(p, s1),
            (Strings{"(move a b c)", "(move c table a)", "(move-to-table a b)"}));
  EXPECT_FALSE(isApplicable(p, s1, parseGroundAction(p, "(move b table c)")));
  EXPECT_FALSE(isApplicable(p, s1, parseGroundAction(p, "(move a b b)")));
}

TEST(Grounder, FeatureCornersByHand) {
  Problem p(loadDomain(test::dataPath("features.pddl")));  // constant: home
  p.addObject("x", "item");
  p.addObject("g", "gadget");
  p.addObject("t", "thing");
  p.addInit("r", {"x", "x"});
  p.addInit("r", {"g", "home"});
  p.addInit("p", {"g"});
  p.addInit("p", {"home"});
  const Strings got = applicableStrings(p, p.initialState());
  EXPECT_EQ(got, (Strings{
                     "(self-loop x)",
                     "(to-home g)",
                     "(toggle)",
                     "(same g g)",
                     "(same home home)",
                     "(unbound g x t)",  // (r g home) rules out ?y = home
                     "(unbound g g t)",
                     "(is-home home)",
                     // (r g home) does not count against g: home is no gadget
                     "(lonely g)",
                     "(lonely home)",
                     "(unlinked g g)",
                     "(unlinked g home)",
                     "(unlinked home g)",
                     "(unlinked home home)",
                 }));
  EXPECT_EQ(test::strings(p, test::bruteForceGround(p, p.initialState())), got);
  // (quiet) fails on (r x x); (s x home g) blocks (lonely g), (s t g home) blocks (unlinked g
  // home).
  p.addInit("s", {"x", "home", "g"});
  p.addInit("s", {"t", "g", "home"});
  Strings blocked = got;
  blocked.erase("(lonely g)");
  blocked.erase("(unlinked g home)");
  blocked.erase("(unlinked home g)");
  EXPECT_EQ(applicableStrings(p, p.initialState()), blocked);
  EXPECT_EQ(test::strings(p, test::bruteForceGround(p, p.initialState())), blocked);
}

TEST(GroundAction, PrintsAndParsesBack) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  for (const auto& a : ground(p, p.initialState())) {
    const std::string text = toString(p, a);
    EXPECT_EQ(parseGroundAction(p, text), a);
  }
  const GroundAction a =
      parseGroundAction(p, "  (PLACE-Pillar-on-table Cyl1 table_large build L0 l1) ");
  EXPECT_EQ(toString(p, a), "(place-pillar-on-table cyl1 table_large build l0 l1)");
}

std::string actionError(const Problem& p, const std::string& text) {
  try {
    parseGroundAction(p, text, "plan.txt", 7);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GroundAction, ParseErrorsNameLineColumnAndWhy) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  EXPECT_EQ(actionError(p, "(place-pillar-on-tabel cyl1 table_large build l0 l1)"),
            "plan.txt:7:2: 'action': unknown action 'place-pillar-on-tabel'");
  EXPECT_EQ(actionError(p, "(place-pillar-on-table cyl1 table_large build l0)"),
            "plan.txt:7:1: 'action': 'place-pillar-on-table' takes 5 arguments, got 4");
  EXPECT_EQ(actionError(p, "(place-pillar-on-table cyl7 table_large build l0 l1)"),
            "plan.txt:7:24: 'action': unknown object 'cyl7'");
  EXPECT_EQ(actionError(p, "(place-pillar-on-table board1 table_large build l0 l1)"),
            "plan.txt:7:24: 'action': 'board1' is a board, but parameter ?p of "
            "'place-pillar-on-table' must be a pillar");
  EXPECT_EQ(actionError(p, "(place-pillar-on-table cyl1 table_large build l0 l1"),
            "plan.txt:7:1: 'action': unbalanced parentheses: this '(' is never closed");
}

// Independent counts of the tower's applicable actions, from the rules as a user reads them:
// levels never run out here (there are more levels than objects).
// How many of `actions` each tower action schema has (every schema listed, zeros included).
std::map<std::string, int> actionCounts(const Problem& p,
                                        const std::vector<GroundAction>& actions) {
  std::map<std::string, int> counts;
  for (const auto& name : {"place-pillar-on-table", "place-pillar-on-board", "place-board-on-1",
                           "place-board-on-2", "place-cup-on-board", "place-cup-on-block"}) {
    counts[name] = 0;
  }
  for (const auto& a : actions) ++counts[p.domain().actions()[a.action].name];
  return counts;
}

std::map<std::string, int> expectedTowerCounts(const Problem& p, const State& s) {
  const Domain& d = p.domain();
  auto is = [&](const char* pred, ObjectId o) {
    return s.holds(Atom::make(*d.findPredicate(pred), {o}));
  };
  auto depthOf = [&](ObjectId o) {
    for (Atom a : s.atoms(*d.findPredicate("depth"))) {
      if (a.arg(0) == o) return static_cast<int>(a.arg(1));
    }
    return -1;
  };
  const TypeId board = *d.findType("board"), pillar = *d.findType("pillar"),
               block = *d.findType("block"), cup = *d.findType("cup");
  int pillarsLeft = 0, boardsLeft = 0, cupsLeft = 0, boardsDone = 0, freeDone = 0,
      freeDoneBlocks = 0;
  std::map<int, int> freeDoneAtDepth;
  for (int i = 0; i < p.numObjects(); ++i) {
    const auto o = static_cast<ObjectId>(i);
    const bool done = is("done", o);
    if (p.isA(o, pillar)) {
      if (!done) ++pillarsLeft;
      if (done && is("free", o)) {
        ++freeDone;
        ++freeDoneAtDepth[depthOf(o)];
        if (p.isA(o, block)) ++freeDoneBlocks;
      }
    }
    if (p.isA(o, board)) (done ? boardsDone : boardsLeft) += 1;
    if (p.isA(o, cup) && !done) ++cupsLeft;
  }
  int pairs = 0;
  for (const auto& [depth, k] : freeDoneAtDepth) pairs += k * (k - 1);
  return {{"place-pillar-on-table", pillarsLeft},
          {"place-pillar-on-board", pillarsLeft * boardsDone},
          {"place-board-on-1", boardsLeft * freeDone},
          {"place-board-on-2", boardsLeft * pairs},
          {"place-cup-on-board", cupsLeft * boardsDone},
          {"place-cup-on-block", cupsLeft * freeDoneBlocks}};
}

TEST(Grounder, HundredObjectRolloutsMatchTheRuleCounts) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    const Problem p = test::makeTowerProblem(test::randomTowerObjects(100, rng));
    ASSERT_GE(p.numObjects(), 200);  // 100 movables, 2 tables, 102 levels
    Grounder g(p);
    std::vector<GroundAction> actions;
    State s = p.initialState(), next;
    int steps = 0, maxActions = 0;
    for (; steps < 200; ++steps) {
      g.applicable(s, actions);
      ASSERT_EQ(actionCounts(p, actions), expectedTowerCounts(p, s))
          << "seed " << seed << " step " << steps;
      ASSERT_EQ(std::set<GroundAction>(actions.begin(), actions.end()).size(), actions.size());
      for (const auto& a : actions) ASSERT_TRUE(isApplicable(p, s, a)) << toString(p, a);
      maxActions = std::max(maxActions, static_cast<int>(actions.size()));
      if (actions.empty()) break;
      apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
      std::swap(s, next);
    }
    // Each step places one object; a rollout can strand boards once every pillar is covered,
    // but every pillar can always be placed.
    EXPECT_EQ(s.atoms(*p.domain().findPredicate("done")).size(), static_cast<size_t>(steps));
    EXPECT_GE(steps, static_cast<int>(p.objectsOfType(*p.domain().findType("pillar")).size()));
    EXPECT_GT(maxActions, 100);
  }
}

TEST(Grounder, ProblemsBeyondTheBitIndexLimitMatchTheRuleCounts) {
  // Over 1024 objects the state index keeps no per-object bit rows: every predicate is indexed
  // per state from the sorted atoms. The same rule counts hold there.
  Rng rng(21);
  const Problem p = test::makeTowerProblem(test::randomTowerObjects(520, rng));
  ASSERT_GT(p.numObjects(), 1024);
  Grounder g(p);
  std::vector<GroundAction> actions;
  State s = p.initialState(), next;
  for (int steps = 0; steps < 25; ++steps) {
    g.applicable(s, actions);
    ASSERT_EQ(actionCounts(p, actions), expectedTowerCounts(p, s)) << "step " << steps;
    ASSERT_EQ(std::set<GroundAction>(actions.begin(), actions.end()).size(), actions.size());
    for (const auto& a : actions) ASSERT_TRUE(isApplicable(p, s, a)) << toString(p, a);
    ASSERT_FALSE(actions.empty());
    apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
    std::swap(s, next);
  }
}

TEST(Grounder, IsReusableAcrossStatesAndAgreesWithTheConvenienceForm) {
  Rng rng(5);
  const Problem p = test::makeTowerProblem(test::randomTowerObjects(40, rng));
  Grounder g(p);
  EXPECT_EQ(&g.problem(), &p);
  std::vector<GroundAction> actions;
  State s = p.initialState();
  for (int k = 0; k < 40; ++k) {
    g.applicable(s, actions);
    EXPECT_EQ(actions, ground(p, s));
    if (actions.empty()) break;
    s = apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s);
  }
  // A grounder fed an unrelated (random) state and then the real one again is unaffected.
  g.applicable(test::randomState(p, rng), actions);
  g.applicable(s, actions);
  EXPECT_EQ(actions, ground(p, s));
}

}  // namespace
}  // namespace lgp::logic
