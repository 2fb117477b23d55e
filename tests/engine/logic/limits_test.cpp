// The limits of the PDDL readers (lgp/logic/limits.hpp) and what they say: deep nesting (the
// crashes of issue 14), file size, name length, counts, binary text and special files.
#include "lgp/logic/limits.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/logic/domain.hpp"
#include "lgp/logic/problem.hpp"
#include "logic_fixtures.hpp"

namespace lgp::logic {
namespace {

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string domainError(const std::string& text) {
  return errorOf([&] { parseDomain(text, "bad.pddl"); });
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// The tower domain with `n` more (and ...) around the first precondition.
std::string towerWithDeepPrecondition(int n) {
  const std::string d = readFile(test::towerDomainPath());
  const size_t i = d.find("(and", d.find(":precondition"));
  size_t j = i;
  for (int depth = 0;; ++j) {
    depth += d[j] == '(' ? 1 : d[j] == ')' ? -1 : 0;
    if (depth == 0) break;
  }
  return d.substr(0, i) + repeat("(and ", n) + d.substr(i, j + 1 - i) + repeat(")", n) +
         d.substr(j + 1);
}

TEST(PddlReaderLimits, ThirtyThousandNestedAndsInAPreconditionAreANestingError) {
  // Crashed with a stack overflow in the condition walk (issue 14, item 1).
  const std::string e = domainError(towerWithDeepPrecondition(30000));
  EXPECT_NE(e.find("bad.pddl:"), std::string::npos) << e;
  EXPECT_NE(e.find("this '(' is nested more than 64 lists deep (the nesting limit of the PDDL "
                   "reader)"),
            std::string::npos)
      << e;
}

TEST(PddlReaderLimits, AMillionBalancedParenthesesAreANestingError) {
  // Crashed in the recursive destructor of the s-expression tree.
  const std::string text = repeat("(", 1000000) + repeat(")", 1000000);
  EXPECT_EQ(domainError(text),
            "bad.pddl:1:65: this '(' is nested more than 64 lists deep (the nesting limit of the "
            "PDDL reader)");
  EXPECT_EQ(errorOf([&] { parseProblem(text, "p.pddl", *test::towerDomain()); }),
            "p.pddl:1:65: this '(' is nested more than 64 lists deep (the nesting limit of the "
            "PDDL reader)");
}

// How deep the lists of `text` nest.
int maxDepth(const std::string& text) {
  int depth = 0, most = 0;
  for (char c : text) {
    depth += c == '(' ? 1 : c == ')' ? -1 : 0;
    most = std::max(most, depth);
  }
  return most;
}

TEST(PddlReaderLimits, NestingUpToTheLimitIsRead) {
  int n = 0;
  while (maxDepth(towerWithDeepPrecondition(n)) < kMaxPddlNesting) ++n;
  ASSERT_EQ(maxDepth(towerWithDeepPrecondition(n)), kMaxPddlNesting);
  // Lists exactly kMaxPddlNesting deep are read, one more is the nesting error.
  const Domain d = parseDomain(towerWithDeepPrecondition(n), "deep.pddl");
  EXPECT_EQ(d.actions().size(), 6u);
  EXPECT_NE(domainError(towerWithDeepPrecondition(n + 1)).find("nested more than 64 lists deep"),
            std::string::npos);
}

TEST(PddlReaderLimits, BinaryTextIsNamedNotEchoed) {
  const std::string elf(
      "\x7f"
      "ELF\x02\x01\x01\x00garbage",
      15);
  EXPECT_EQ(domainError(elf), "bad.pddl: is not a text file (byte 0x02 at offset 4)");
  const std::string nul("(define\0(domain d))", 19);
  EXPECT_EQ(domainError(nul), "bad.pddl: is not a text file (byte 0x00 at offset 7)");
  // A byte beyond ASCII in a name: named by its value, never copied into the message.
  const std::string e = domainError("(define (domain caf\xc3\xa9))");
  EXPECT_EQ(e,
            "bad.pddl:1:20: unexpected byte 0xc3: names are ASCII letters, digits and "
            "punctuation");
}

TEST(PddlReaderLimits, FileSizeAndNameLength) {
  EXPECT_EQ(domainError(std::string(kMaxPddlBytes + 1, ' ')),
            "bad.pddl: the file is 8388609 bytes; the limit is 8388608 bytes (8 MB)");
  const std::string longName(kMaxPddlNameLength + 1, 'p');
  EXPECT_EQ(domainError("(define (domain " + longName + "))"),
            "bad.pddl:1:17: a name longer than 256 characters (the name length limit): "
            "'pppppppppppppppppppp...'");
  // 256 characters are fine.
  EXPECT_EQ(parseDomain("(define (domain " + std::string(kMaxPddlNameLength, 'p') + "))", "ok")
                .name()
                .size(),
            kMaxPddlNameLength);
}

TEST(PddlReaderLimits, CountsOfTypesAndActions) {
  std::string types;
  for (int i = 0; i < kMaxTypes; ++i) types += " t" + std::to_string(i);
  // kMaxTypes names and `object` make one more than the limit: the last name is named.
  const std::string e = domainError("(define (domain d) (:types" + types + "))");
  EXPECT_NE(e.find("'types': too many types (at most 1024)"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.pddl:1:"), std::string::npos) << e;
  std::string actions;
  for (int i = 0; i <= kMaxActions; ++i) actions += "\n(:action a" + std::to_string(i) + ")";
  EXPECT_EQ(domainError("(define (domain d)" + actions + ")"),
            "bad.pddl:1026:1: 'action a1024': too many actions (at most 1024)");
}

TEST(PddlReaderLimits, DomainFileThatIsADirectoryOrAFifo) {
  const std::string dir = testing::TempDir() + "/pddl_limits_dir";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(errorOf([&] { loadDomain(dir); }), dir + ": the domain file is a directory");
  const std::string fifo = testing::TempDir() + "/pddl_limits_fifo";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Never opened: opening a FIFO for reading would block this test.
  EXPECT_EQ(errorOf([&] { loadDomain(fifo); }),
            fifo + ": the domain file is a FIFO (named pipe), not a regular file");
  ::unlink(fifo.c_str());
  EXPECT_EQ(errorOf([&] { loadDomain(dir + "/missing.pddl"); }),
            dir + "/missing.pddl: the domain file does not exist");
}

TEST(PddlReaderLimits, TheTowerDomainRecordsWhereItsSectionsStart) {
  const Domain& d = *test::towerDomain();
  EXPECT_GT(d.sections().define.line, 0);
  EXPECT_GT(d.sections().types.line, d.sections().define.line);
  EXPECT_GT(d.sections().predicates.line, d.sections().types.line);
}

}  // namespace
}  // namespace lgp::logic
