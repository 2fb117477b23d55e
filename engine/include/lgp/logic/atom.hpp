#pragma once
// Interned symbols and packed ground atoms: the small integers the search moves around.
//
// Objects, types and predicates are interned as indices (names live in the Domain and Problem).
// A ground atom such as (supports table1 cyl2) is one 64-bit key: the predicate in the top 12
// bits, then up to kMaxArity arguments of 13 bits each, unused arguments zero. Sorting keys
// sorts atoms by (predicate, arg0, arg1, ...), so all atoms of one predicate are contiguous in a
// State and all atoms of one predicate with a given first argument are contiguous within it.

#include <cassert>
#include <compare>
#include <cstdint>
#include <span>

namespace lgp::logic {

using ObjectId = std::uint16_t;     // index into Problem objects (domain constants first)
using PredicateId = std::uint16_t;  // index into Domain::predicates
using TypeId = std::uint16_t;       // index into Domain::types; 0 is the root type `object`

inline constexpr int kMaxArity = 4;          // arguments of a predicate
inline constexpr int kMaxParameters = 8;     // parameters of an action
inline constexpr int kMaxObjects = 8192;     // objects of a problem (13-bit ids)
inline constexpr int kMaxPredicates = 4095;  // predicates of a domain (12-bit ids, the last unused)

/// A ground atom packed into one sortable, hashable 64-bit key.
struct Atom {
  static constexpr int kArgBits = 13;
  static constexpr int kPredShift = 64 - 12;
  static constexpr std::uint64_t kArgMask = (std::uint64_t{1} << kArgBits) - 1;

  std::uint64_t key = 0;

  static constexpr int argShift(int i) { return kPredShift - kArgBits * (i + 1); }

  /// Packs predicate `p` applied to `args` (at most kMaxArity; arity is the Domain's business).
  static constexpr Atom make(PredicateId p, std::span<const ObjectId> args) {
    assert(args.size() <= kMaxArity && p < kMaxPredicates);
    std::uint64_t k = std::uint64_t{p} << kPredShift;
    for (std::size_t i = 0; i < args.size(); ++i) {
      assert(args[i] < kMaxObjects);
      k |= std::uint64_t{args[i]} << argShift(static_cast<int>(i));
    }
    return Atom{k};
  }
  static constexpr Atom make(PredicateId p, std::initializer_list<ObjectId> args) {
    return make(p, std::span<const ObjectId>(args.begin(), args.size()));
  }

  constexpr PredicateId predicate() const { return static_cast<PredicateId>(key >> kPredShift); }
  constexpr ObjectId arg(int i) const {
    return static_cast<ObjectId>((key >> argShift(i)) & kArgMask);
  }
  /// The smallest and one-past-largest keys of predicate `p`: the bounds of its range in a State.
  static constexpr std::uint64_t firstKey(PredicateId p) { return std::uint64_t{p} << kPredShift; }
  static constexpr std::uint64_t endKey(PredicateId p) {
    return std::uint64_t{p + 1u} << kPredShift;
  }

  constexpr auto operator<=>(const Atom&) const = default;
};

/// The per-atom term of State::hash(): a strong 64-bit mix of the key (splitmix64 finalizer).
constexpr std::uint64_t atomHash(Atom a) {
  std::uint64_t z = a.key + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace lgp::logic
