#include "lgp/logic/problem.hpp"

#include <gtest/gtest.h>

#include "lgp/core/error.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

std::shared_ptr<const Domain> blocksDomain() {
  static const auto d = std::make_shared<const Domain>(loadDomain(test::dataPath("blocks.pddl")));
  return d;
}

std::shared_ptr<const Domain> moveDomain() {
  static const auto d =
      std::make_shared<const Domain>(loadDomain(test::dataPath("move-blocks.pddl")));
  return d;
}

std::string problemError(const std::string& text, std::shared_ptr<const Domain> d) {
  try {
    parseProblem(text, "p.pddl", std::move(d));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Problem, ParsesABlocksProblem) {
  const Problem p = loadProblem(test::dataPath("blocks-3.pddl"), blocksDomain());
  EXPECT_EQ(p.name(), "blocks-3");
  ASSERT_EQ(p.numObjects(), 3);
  EXPECT_EQ(p.objectName(2), "c");
  EXPECT_EQ(p.init().size(), 6u);
  const State s = p.initialState();
  EXPECT_TRUE(s.holds(p.atom("on", {"c", "a"})));
  EXPECT_TRUE(s.holds(p.atom("handempty", {})));
  EXPECT_FALSE(s.holds(p.atom("on", {"a", "c"})));
  EXPECT_EQ(p.goalPositive().size(), 2u);
  EXPECT_FALSE(p.goalHolds(s));
  EXPECT_TRUE(p.goalHolds(State({p.atom("on", {"a", "b"}), p.atom("on", {"b", "c"})})));
}

TEST(Problem, ParsesTheTowerProblemLikeTheProgrammaticOne) {
  const Problem parsed = loadProblem(test::dataPath("tower-3.pddl"), test::towerDomain());
  const Problem built = test::makeTowerProblem({.cylinders = 2, .boards = 1, .levels = 4});
  ASSERT_EQ(parsed.numObjects(), built.numObjects());
  for (int o = 0; o < built.numObjects(); ++o) {
    EXPECT_EQ(parsed.objectName(static_cast<ObjectId>(o)),
              built.objectName(static_cast<ObjectId>(o)));
  }
  EXPECT_EQ(parsed.initialState(), built.initialState());
  EXPECT_EQ(facts(parsed, parsed.initialState()), facts(built, built.initialState()));
}

TEST(Problem, DomainConstantsAreTheFirstObjects) {
  Problem p(moveDomain());
  ASSERT_EQ(p.numObjects(), 1);
  EXPECT_EQ(p.objectName(0), "table");
  const ObjectId a = p.addObject("A", "block");
  EXPECT_EQ(a, 1);
  EXPECT_EQ(p.findObject("a"), a);
  EXPECT_TRUE(p.isA(a, *p.domain().findType("place")));
  EXPECT_FALSE(p.isA(0, *p.domain().findType("block")));
  const TypeId place = *p.domain().findType("place");
  EXPECT_EQ(std::vector<ObjectId>(p.objectsOfType(place).begin(), p.objectsOfType(place).end()),
            (std::vector<ObjectId>{0, 1}));
  EXPECT_EQ(p.toString(p.atom("on", {"a", "table"})), "(on a table)");
}

TEST(Problem, ProgrammaticErrorsNameTheField) {
  Problem p(moveDomain());
  p.addObject("a", "block");
  EXPECT_THROW(
      {
        try {
          p.addObject("A", "block");
        } catch (const InputError& e) {
          EXPECT_STREQ(e.what(), "'objects': object 'a' is declared twice");
          throw;
        }
      },
      InputError);
  EXPECT_THROW(p.addObject("b", "brick"), InputError);
  try {
    p.addObject("red block", "block");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "'objects': 'red block' is not a valid object name (no spaces, parentheses or "
                 "';', and no leading '?' or ':')");
  }
  EXPECT_THROW(p.addObject("?x", "block"), InputError);
  try {
    p.atom("on", {"table", "a"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "'atom': 'table' is a place, but argument 1 of 'on' must be a block");
  }
  try {
    p.atom("on", {"a"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "'atom': 'on' takes 2 arguments, got 1");
  }
  EXPECT_THROW(p.atom("under", {"a", "a"}), InputError);
  EXPECT_THROW(p.atom("on", {"a", "z"}), InputError);
}

TEST(ProblemParserErrors, FileLineColumnAndMessage) {
  const std::string head = "(define (problem p) (:domain blocks)\n  (:objects a b)\n";
  EXPECT_EQ(problemError(head + "  (:init (on a c)))", blocksDomain()),
            "p.pddl:3:16: 'init': unknown object 'c'");
  EXPECT_EQ(problemError(head + "  (:init (on a)))", blocksDomain()),
            "p.pddl:3:10: 'init': 'on' takes 2 arguments, got 1");
  EXPECT_EQ(problemError(head + "  (:init (above a b)))", blocksDomain()),
            "p.pddl:3:11: 'init': unknown predicate 'above'");
  EXPECT_EQ(problemError(head + "  (:init (not (on a b))))", blocksDomain()),
            "p.pddl:3:10: 'init': the initial state lists true atoms only (closed world): drop "
            "the 'not'");
  EXPECT_EQ(problemError(head + "  (:init) (:metric minimize (total-cost)))", blocksDomain()),
            "p.pddl:3:12: 'problem': unsupported section ':metric' (this PDDL subset has "
            ":domain, :requirements, :objects, :init and :goal)");
  EXPECT_EQ(
      problemError(head + "  (:init (on a b)) (:goal (or (on a b) (on b a))))", blocksDomain()),
      "p.pddl:3:28: 'goal': 'or' is not supported in this PDDL subset (a goal is a "
      "conjunction of ground atoms and negated ground atoms)");
  EXPECT_EQ(problemError("(define (problem p) (:domain tower) (:objects a))", blocksDomain()),
            "p.pddl:1:30: 'domain': the problem is for domain 'tower', but the domain is "
            "'blocks'");
  EXPECT_EQ(problemError("(define (problem p) (:objects a))", blocksDomain()),
            "p.pddl:1:1: 'problem': missing (:domain NAME)");
  EXPECT_EQ(problemError("(define (problem p) (:domain blocks) (:objects a b A))", blocksDomain()),
            "p.pddl:1:52: 'objects': object 'a' is declared twice");
  EXPECT_EQ(problemError("(define (problem p) (:domain move-blocks)\n"
                         "  (:objects x - block table - place))",
                         moveDomain()),
            "p.pddl:2:23: 'objects': object 'table' is declared twice (it is a constant of the "
            "domain)");
  EXPECT_EQ(problemError("(define (problem p) (:domain move-blocks)\n  (:objects x - brick))",
                         moveDomain()),
            "p.pddl:2:17: 'objects': unknown type 'brick'");
  EXPECT_EQ(problemError("(define (problem p) (:domain move-blocks)\n"
                         "  (:objects x - block) (:init (on table x)))",
                         moveDomain()),
            "p.pddl:2:35: 'init': 'table' is a place, but argument 1 of 'on' must be a block");
  EXPECT_EQ(problemError(head + "  (:init (on a b)", blocksDomain()),
            "p.pddl:3:3: unbalanced parentheses: this '(' is never closed");
  EXPECT_EQ(problemError(head + "  (:init (on a b)\n  (:goal (on b a)))", blocksDomain()),
            "p.pddl:3:3: unbalanced parentheses: this '(' is probably never closed: ':goal' at "
            "line 4, column 4 ended up inside it");
}

}  // namespace
}  // namespace lgp::logic
