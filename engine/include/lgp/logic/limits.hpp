#pragma once
// The limits of the PDDL readers (parseDomain, parseProblem), in one place. Input beyond a limit
// is an lgp::InputError that names the limit, the file and, where there is one, the line and
// column. The id widths in atom.hpp add kMaxArity, kMaxParameters, kMaxObjects (which bounds the
// objects of a problem and the constants of a domain) and kMaxPredicates.

#include <cstddef>

namespace lgp::logic {

// The shipped tower domain is 7 KB and a 1000-object problem about 150 KB.
inline constexpr std::size_t kMaxPddlBytes = std::size_t{8}
                                             << 20;  // bytes of a domain/problem file

// Lists inside lists: (define (:action (:precondition (and (not (exists (?x) (p ?x))))))) is 7
// deep. The readers walk conditions recursively; this bound keeps that walk a few hundred stack
// frames at most, far inside an 8 MiB stack even under AddressSanitizer.
inline constexpr int kMaxPddlNesting = 64;

// Characters of a name (a type, predicate, action, object or variable); names become frame and
// object names in messages, JSON and the UI.
inline constexpr std::size_t kMaxPddlNameLength = 256;

inline constexpr int kMaxTypes = 1024;    // types of a domain, `object` included
inline constexpr int kMaxActions = 1024;  // actions of a domain

}  // namespace lgp::logic
