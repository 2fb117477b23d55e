#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/logic/domain.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

// The full message of the InputError that parsing `text` as "bad.pddl" throws.
std::string domainError(const std::string& text) {
  try {
    parseDomain(text, "bad.pddl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const Action& actionNamed(const Domain& d, const std::string& name) {
  auto id = d.findAction(name);
  EXPECT_TRUE(id.has_value()) << name;
  return d.actions().at(id.value_or(0));
}

TEST(DomainParser, ReadsTheTowerDomain) {
  const Domain d = loadDomain(test::towerDomainPath());
  EXPECT_EQ(d.name(), "tower");
  EXPECT_EQ(d.requirements(),
            (std::vector<std::string>{":strips", ":typing", ":negative-preconditions", ":equality",
                                      ":existential-preconditions"}));
  // object + table board pillar cup level cylinder block
  ASSERT_EQ(d.types().size(), 8u);
  const TypeId object = 0, pillar = *d.findType("pillar"), cylinder = *d.findType("cylinder");
  EXPECT_TRUE(d.isSubtype(cylinder, pillar));
  EXPECT_TRUE(d.isSubtype(*d.findType("block"), pillar));
  EXPECT_TRUE(d.isSubtype(pillar, object));
  EXPECT_FALSE(d.isSubtype(*d.findType("board"), pillar));
  EXPECT_FALSE(d.isSubtype(pillar, cylinder));

  ASSERT_EQ(d.predicates().size(), 7u);
  const Predicate& supports = d.predicates()[*d.findPredicate("supports")];
  EXPECT_EQ(supports.arity(), 2);
  EXPECT_EQ(d.predicates()[*d.findPredicate("free")].parameterTypes, std::vector<TypeId>{pillar});

  ASSERT_EQ(d.actions().size(), 6u);
  const Action& on2 = actionNamed(d, "place-board-on-2");
  EXPECT_EQ(on2.parameterNames,
            (std::vector<std::string>{"?b", "?from", "?p1", "?p2", "?d", "?db"}));
  EXPECT_EQ(on2.parameterTypes[2], pillar);
  ASSERT_EQ(on2.precondition.size(), 11u);
  const Literal& neq = on2.precondition[2];  // (not (= ?p1 ?p2))
  EXPECT_EQ(neq.kind, Literal::Kind::kEquality);
  EXPECT_TRUE(neq.negated);
  EXPECT_EQ(neq.atom.args[0], (Term{Term::Kind::kVariable, 2}));
  EXPECT_EQ(neq.atom.args[1], (Term{Term::Kind::kVariable, 3}));
  const Literal& notDone = on2.precondition[9];  // (not (done ?b))
  EXPECT_EQ(notDone.kind, Literal::Kind::kAtom);
  EXPECT_TRUE(notDone.negated);
  EXPECT_EQ(notDone.atom.predicate, *d.findPredicate("done"));
  // (not (exists (?o - object) (supports ?b ?o))): nothing rests on the board it moves.
  const Literal& clear = on2.precondition[10];
  EXPECT_EQ(clear.kind, Literal::Kind::kAtom);
  EXPECT_TRUE(clear.negated);
  EXPECT_EQ(clear.atom.predicate, *d.findPredicate("supports"));
  EXPECT_EQ(clear.atom.args[0], (Term{Term::Kind::kVariable, 0}));
  EXPECT_EQ(clear.atom.args[1], (Term{Term::Kind::kAny, object}));
  for (const Action& a : d.actions()) {  // every action checks that what it moves is clear
    const auto n =
        std::count_if(a.precondition.begin(), a.precondition.end(), [](const Literal& l) {
          return l.atom.arity == 2 && l.atom.args[1].kind == Term::Kind::kAny;
        });
    EXPECT_EQ(n, 1) << a.name;
  }
  EXPECT_EQ(on2.addEffects.size(), 5u);     // supports x2, done, movable, depth
  EXPECT_EQ(on2.deleteEffects.size(), 3u);  // supports, free x2
  EXPECT_EQ(actionNamed(d, "place-cup-on-block").parameterTypes[2], *d.findType("block"));
}

TEST(DomainParser, ReadsUntypedBlocksWorld) {
  const Domain d = loadDomain(test::dataPath("blocks.pddl"));
  EXPECT_EQ(d.name(), "blocks");
  EXPECT_EQ(d.types().size(), 1u);  // only `object`
  EXPECT_EQ(d.predicates().size(), 5u);
  EXPECT_EQ(d.predicates()[*d.findPredicate("handempty")].arity(), 0);
  const Action& unstack = actionNamed(d, "unstack");
  EXPECT_EQ(unstack.numParameters(), 2);
  EXPECT_EQ(unstack.parameterTypes, (std::vector<TypeId>{0, 0}));
  EXPECT_EQ(unstack.precondition.size(), 3u);
  EXPECT_EQ(unstack.addEffects.size(), 2u);
  EXPECT_EQ(unstack.deleteEffects.size(), 3u);
  EXPECT_EQ(actionNamed(d, "put-down").precondition.size(), 1u);  // a bare atom, no (and ...)
}

TEST(DomainParser, NamesAreCaseInsensitiveAndConstantsResolve) {
  const Domain d = loadDomain(test::dataPath("move-blocks.pddl"));
  EXPECT_EQ(d.name(), "move-blocks");  // written (DOMAIN Move-Blocks)
  EXPECT_TRUE(d.findType("BLOCK").has_value());
  EXPECT_TRUE(d.findAction("Move-To-Table").has_value());
  ASSERT_EQ(d.constants().size(), 1u);
  EXPECT_EQ(d.constants()[0].name, "table");
  EXPECT_EQ(d.constants()[0].type, *d.findType("place"));
  const Action& toTable = actionNamed(d, "move-to-table");
  // (on ?b TABLE): the constant, written in capitals.
  ASSERT_EQ(toTable.addEffects.size(), 1u);
  EXPECT_EQ(toTable.addEffects[0].args[1], (Term{Term::Kind::kConstant, 0}));
  const Action& move = actionNamed(d, "move");
  ASSERT_EQ(move.precondition.size(), 6u);
  EXPECT_EQ(move.precondition[5].kind, Literal::Kind::kEquality);
  EXPECT_EQ(move.precondition[5].atom.args[1], (Term{Term::Kind::kConstant, 0}));
}

TEST(DomainParser, DeclarationsMayFollowTheActionsAndTypesMayComeInAnyOrder) {
  const Domain d = parseDomain(R"(
    (define (domain late)
      (:action a :parameters (?x - small) :precondition (p ?x) :effect (not (p ?x)))
      (:types small - big  big)   ; a child before its parent
      (:predicates (p ?x - big)))
  )",
                               "late.pddl");
  EXPECT_TRUE(d.isSubtype(*d.findType("small"), *d.findType("big")));
  EXPECT_EQ(d.actions()[0].parameterTypes[0], *d.findType("small"));
}

TEST(DomainParserErrors, UnbalancedParentheses) {
  EXPECT_EQ(domainError("(define (domain d))\n)"),
            "bad.pddl:2:1: unbalanced parentheses: ')' without a matching '('");
  EXPECT_EQ(domainError("(define (domain d)\n  (:predicates (p ?x)\n"),
            "bad.pddl:2:3: unbalanced parentheses: this '(' is never closed");
  // A precondition left open swallows the :effect: the error points at the culprit.
  const std::string path = test::dataPath("unclosed.pddl");
  try {
    loadDomain(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ":5:19: unbalanced parentheses: this '(' is probably never closed: "
                  "':effect' at line 6, column 5 ended up inside it");
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 19);
  }
  EXPECT_EQ(domainError("; nothing but a comment\n"),
            "bad.pddl:1:1: empty input: expected (define ...)");
}

TEST(DomainParserErrors, UnexpectedTokens) {
  EXPECT_EQ(domainError("(define (domain d) foo)"),
            "bad.pddl:1:20: 'domain': expected a section like (:predicates ...), got 'foo'");
  EXPECT_EQ(domainError("(define (domain d)\n  (:predicates (p ?x))\n"
                        "  (:action a :parameters (?x) :pre (p ?x)))"),
            "bad.pddl:3:31: 'action a': unexpected ':pre' (expected :parameters, :precondition "
            "or :effect)");
  EXPECT_EQ(domainError("(define (problem p))"),
            "bad.pddl:1:9: 'domain': expected (domain NAME) after 'define', got '(problem ...)'");
  EXPECT_EQ(domainError("(define (domain d) (:functions (f)))"),
            "bad.pddl:1:21: 'domain': unsupported section ':functions' (this PDDL subset has "
            ":requirements, :types, :constants, :predicates and :action)");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x))\n"
                        "  (:action a :parameters (?x) :precondition (or (p ?x) (p ?x))))"),
            "bad.pddl:2:46: 'action a: precondition': 'or' is not supported in this PDDL subset "
            "(a precondition is a conjunction of atoms, negated atoms, (= ...) and "
            "(not (exists (?v - type) atom)))");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x)) (:define (domain e)))"),
            "bad.pddl:1:42: 'domain': unsupported section ':define' (this PDDL subset has "
            ":requirements, :types, :constants, :predicates and :action)");
  EXPECT_EQ(domainError("(define (domain d)) (define (domain e))"),
            "bad.pddl:1:21: unexpected '(define ...)' after the end of the definition");
}

TEST(DomainParserErrors, UnsupportedRequirementNamesTheSupportedOnes) {
  EXPECT_EQ(domainError("(define (domain d)\n  (:requirements :strips :fluents))"),
            "bad.pddl:2:26: 'requirements': unsupported requirement ':fluents' (supported: "
            ":strips :typing :negative-preconditions :equality :existential-preconditions)");
}

// Line 4 of each case below (after kHead), with the columns of its tokens:
//   (:action a :parameters (?x) :precondition (and ...
//   3        12            26   31            45
const std::string kHead =
    "(define (domain d)\n  (:types pillar table)\n"
    "  (:predicates (free ?x - pillar) (on ?x ?y))\n";

TEST(DomainParserErrors, UnknownPredicateWrongArityUndeclaredVariable) {
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition (and (fre ?x)) "
                                ":effect ()))"),
            "bad.pddl:4:51: 'action a: precondition': unknown predicate 'fre'");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition (and (free ?x ?x)) "
                                ":effect ()))"),
            "bad.pddl:4:50: 'action a: precondition': 'free' takes 1 argument, got 2");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition (and (free ?y)) "
                                ":effect ()))"),
            "bad.pddl:4:56: 'action a: precondition': undeclared variable '?y' (parameters: ?x)");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition () :effect (on ?x)))"),
            "bad.pddl:4:56: 'action a: effect': 'on' takes 2 arguments, got 1");
}

TEST(DomainParserErrors, NegatedExistentials) {
  // (on ?x ?y) untyped; columns as in kHead's comment: the precondition starts at 45.
  const std::string a = kHead + "  (:action a :parameters (?x - pillar) :precondition ";
  auto err = [&](const std::string& pre) { return domainError(a + pre + " :effect ()))"); };
  EXPECT_EQ(err("(not (exists (?o) (on ?x ?o)))"), "(no error)");
  EXPECT_EQ(err("(exists (?o) (on ?x ?o))"),
            "bad.pddl:4:55: 'action a: precondition': 'exists' is not supported in this PDDL "
            "subset (a precondition is a conjunction of atoms, negated atoms, (= ...) and "
            "(not (exists (?v - type) atom)))");
  EXPECT_EQ(err("(not (exists (?o) (on ?o ?o)))"),
            "bad.pddl:4:79: 'action a: precondition': '?o' appears twice in the atom (a "
            "variable of a negated 'exists' may appear once)");
  EXPECT_EQ(err("(not (exists (?o ?q) (on ?x ?o)))"),
            "bad.pddl:4:71: 'action a: precondition': '?q' does not appear in the atom");
  EXPECT_EQ(err("(not (exists (?x) (on ?x ?x)))"),
            "bad.pddl:4:68: 'action a: precondition': '?x' is already a parameter of the action");
  EXPECT_EQ(err("(not (exists (?o) (and (on ?x ?o) (on ?o ?x))))"),
            "bad.pddl:4:72: 'action a: precondition': the body of a negated 'exists' must be one "
            "atom like (supports ?x ?o), got '(and ...)'");
  EXPECT_EQ(err("(not (exists (?o - table) (free ?o)))"),
            "bad.pddl:4:86: 'action a: precondition': '?o' is a table, but argument 1 of 'free' "
            "must be a pillar");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition () :effect "
                                "(not (exists (?o) (on ?x ?o)))))"),
            "bad.pddl:4:62: 'action a: effect': 'exists' is not supported in this PDDL subset "
            "(an effect is a conjunction of atoms and negated atoms)");
}

TEST(DomainParserErrors, AddEffectsMustBeWellTyped) {
  // A test may name a variable of a wider type (it just never matches the others); an add effect
  // may not: (free ?x) with ?x an object would assert (free table). Deleting it is harmless.
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition (free ?x) "
                                ":effect (not (free ?x))))"),
            "(no error)");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?x) :precondition () "
                                ":effect (free ?x)))"),
            "bad.pddl:4:62: 'action a: effect': '?x' is a object, but argument 1 of 'free' must "
            "be a pillar (an add effect asserts it)");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (or ?x)))"),
            "bad.pddl:1:34: 'predicate or': 'or' is reserved and cannot be a predicate");
}

TEST(DomainParserErrors, UnknownTypeTypeClashAndDuplicates) {
  EXPECT_EQ(
      domainError(kHead + "  (:action a :parameters (?x - thing) :precondition () :effect ()))"),
      "bad.pddl:4:32: 'action a: parameters': unknown type 'thing'");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters (?t - table) :precondition (free ?t)))"),
            "bad.pddl:4:59: 'action a: precondition': '?t' is a table, but argument 1 of 'free' "
            "must be a pillar");
  EXPECT_EQ(domainError(kHead + "  (:action a :parameters () :effect ())\n"
                                "  (:action A :parameters () :effect ()))"),
            "bad.pddl:5:12: 'action a': action 'a' is defined twice (first at line 4)");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p) (P ?x)))"),
            "bad.pddl:1:38: 'predicate p': predicate 'p' is declared twice");
  EXPECT_EQ(domainError("(define (domain d) (:types a b a))"),
            "bad.pddl:1:32: 'types': type 'a' is declared twice (first at line 1)");
  EXPECT_EQ(domainError("(define (domain d) (:types a - b b - a))"),
            "bad.pddl:1:28: 'types': type 'a' is its own ancestor");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x - (either a b))))"),
            "bad.pddl:1:41: 'predicate p': '(either ...)' types are not supported in this PDDL "
            "subset");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?x))\n"
                        "  (:action a :parameters (?x ?x) :effect (p ?x)))"),
            "bad.pddl:2:30: 'action a: parameters': parameter '?x' is declared twice");
  EXPECT_EQ(domainError("(define (domain d) (:predicates (p ?a ?b ?c ?d ?e)))"),
            "bad.pddl:1:33: 'predicate p': predicates of more than 4 arguments are not supported");
}

TEST(DomainParserErrors, ErrorsInTheTowerDomainPointIntoIt) {
  // The message the brief promises: file, line, column and the action's precondition.
  const std::string original = readFile(test::towerDomainPath());
  const std::string good = "(not (= ?p1 ?p2)) (free ?p1)";
  const size_t at = original.find(good);
  ASSERT_NE(at, std::string::npos);
  std::string text = original;
  text.replace(at, good.size(), "(not (= ?p1 ?p2)) (fre ?p1)");
  const size_t fre = at + std::string("(not (= ?p1 ?p2)) (").size();
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + fre, '\n'));
  const int column = static_cast<int>(fre - text.rfind('\n', fre - 1));
  try {
    parseDomain(text, "tower.pddl");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), column);
    EXPECT_EQ(e.field(), "action place-board-on-2: precondition");
    EXPECT_EQ(std::string(e.what()),
              "tower.pddl:" + std::to_string(line) + ":" + std::to_string(column) +
                  ": 'action place-board-on-2: precondition': unknown predicate 'fre'");
  }
}

}  // namespace
}  // namespace lgp::logic
