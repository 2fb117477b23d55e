#include "lgp/logic/state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <unordered_set>

#include "lgp/core/rng.hpp"
#include "lgp/logic/ground_action.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

TEST(State, IsCanonicalWhateverTheOrderAndDuplicates) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  std::vector<Atom> atoms = p.init();
  const State a(atoms);
  Rng rng(3);
  for (int k = 0; k < 5; ++k) {
    rng.shuffle(atoms);
    std::vector<Atom> doubled = atoms;
    doubled.insert(doubled.end(), atoms.begin(), atoms.begin() + 3);
    const State b(doubled);
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.hash(), b.hash());
    EXPECT_EQ(b.size(), atoms.size());
  }
  EXPECT_TRUE(std::is_sorted(a.atoms().begin(), a.atoms().end()));
  atoms.pop_back();
  const State c(atoms);
  EXPECT_NE(a, c);
  EXPECT_NE(a.hash(), c.hash());
  EXPECT_EQ(std::hash<State>{}(a), a.hash());
}

TEST(State, FactsArePrintableInCanonicalOrder) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  EXPECT_EQ(facts(p, p.initialState()),
            (std::vector<std::string>{"(supports table_large cyl1)", "(supports table_large cyl2)",
                                      "(supports table_large board1)", "(free cyl1)", "(free cyl2)",
                                      "(build-site build)", "(depth build l0)", "(next l0 l1)",
                                      "(next l1 l2)", "(next l2 l3)"}));
  EXPECT_EQ(toString(p, State({p.atom("free", {"cyl2"}), p.atom("done", {"cyl1"})})),
            "(done cyl1) (free cyl2)");
}

TEST(State, AtomsOfAPredicateAndHolds) {
  const Problem p = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  const State s = p.initialState();
  const PredicateId supports = *p.domain().findPredicate("supports");
  const auto all = s.atoms(supports);
  ASSERT_EQ(all.size(), 3u);
  for (Atom a : all) {
    EXPECT_EQ(a.predicate(), supports);
    EXPECT_EQ(p.objectName(a.arg(0)), "table_large");
  }
  EXPECT_EQ(p.objectName(all[2].arg(1)), "board1");
  EXPECT_TRUE(s.atoms(*p.domain().findPredicate("done")).empty());
  EXPECT_EQ(s.atoms(supports, *p.findObject("table_large")).size(), 3u);
  EXPECT_TRUE(s.atoms(supports, *p.findObject("build")).empty());
  const State t =
      apply(p, parseGroundAction(p, "(place-pillar-on-table cyl2 table_large build l0 l1)"), s);
  ASSERT_EQ(t.atoms(supports, *p.findObject("build")).size(), 1u);
  EXPECT_EQ(p.toString(t.atoms(supports, *p.findObject("build"))[0]), "(supports build cyl2)");
  EXPECT_EQ(t.atoms(supports, *p.findObject("table_large")).size(), 2u);
  EXPECT_EQ(s.atoms(*p.domain().findPredicate("next")).size(), 3u);
  EXPECT_TRUE(s.holds(p.atom("depth", {"build", "l0"})));
  EXPECT_FALSE(s.holds(p.atom("depth", {"build", "l1"})));
  EXPECT_FALSE(State().holds(p.atom("depth", {"build", "l0"})));
}

TEST(State, AtomPackingRoundTrips) {
  const ObjectId args[] = {8191, 0, 4097, 17};
  const Atom a = Atom::make(4094, args);
  EXPECT_EQ(a.predicate(), 4094);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(a.arg(i), args[i]);
  EXPECT_LT(Atom::make(3, {9, 9}), Atom::make(4, {0, 0}));
  EXPECT_LT(Atom::make(3, {1, 9}), Atom::make(3, {2, 0}));
}

TEST(Apply, DeletesThenAddsAndKeepsTheHashExact) {
  const Domain d = parseDomain(R"(
    (define (domain refresh)
      (:predicates (p ?x) (q ?x) (r ?x ?y))
      (:action refresh :parameters (?x ?y)
        :precondition (p ?x)
        :effect (and (not (p ?x)) (p ?x) (not (q ?x)) (r ?x ?y) (r ?y ?x) (not (q ?y))))))",
                               "refresh.pddl");
  Problem p(d);
  p.addObject("a", 0);
  p.addObject("b", 0);
  p.addInit("p", {"a"});
  p.addInit("q", {"a"});
  p.addInit("q", {"b"});
  const State s = p.initialState();
  const GroundAction aa = parseGroundAction(p, "(refresh a a)");
  const State t = apply(p, aa, s);
  // p stays (delete, then add), q a goes, (r a a) is added once although added twice.
  EXPECT_EQ(toString(p, t), "(p a) (q b) (r a a)");
  EXPECT_EQ(t.hash(), State(std::vector<Atom>(t.atoms().begin(), t.atoms().end())).hash());
  const State u = apply(p, parseGroundAction(p, "(refresh a b)"), s);
  EXPECT_EQ(toString(p, u), "(p a) (r a b) (r b a)");
  EXPECT_EQ(u.hash(), State(std::vector<Atom>(u.atoms().begin(), u.atoms().end())).hash());
}

TEST(Apply, IncrementalHashMatchesRecomputedAlongRollouts) {
  Rng rng(11);
  const Problem p = test::makeTowerProblem(test::randomTowerObjects(30, rng));
  Grounder g(p);
  std::vector<GroundAction> actions;
  State s = p.initialState(), next;
  std::unordered_set<std::uint64_t> seen;
  for (int step = 0; step < 200; ++step) {
    g.applicable(s, actions);
    if (actions.empty()) break;
    apply(p, actions[rng.integer(static_cast<int>(actions.size()))], s, next);
    std::swap(s, next);
    const State fresh(std::vector<Atom>(s.atoms().begin(), s.atoms().end()));
    ASSERT_EQ(s, fresh);
    ASSERT_EQ(s.hash(), fresh.hash());
    EXPECT_TRUE(seen.insert(s.hash()).second);  // every step places one more object
  }
}

}  // namespace
}  // namespace lgp::logic
