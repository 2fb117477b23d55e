#include "lgp/logic/state.hpp"

#include <algorithm>

namespace lgp::logic {

State::State(std::vector<Atom> atoms) : atoms_(std::move(atoms)) {
  std::sort(atoms_.begin(), atoms_.end());
  atoms_.erase(std::unique(atoms_.begin(), atoms_.end()), atoms_.end());
  for (Atom a : atoms_) hash_ += atomHash(a);
}

std::span<const Atom> State::atoms(PredicateId p) const {
  auto lo = std::lower_bound(atoms_.begin(), atoms_.end(), Atom{Atom::firstKey(p)});
  auto hi = std::lower_bound(lo, atoms_.end(), Atom{Atom::endKey(p)});
  return {atoms_.data() + (lo - atoms_.begin()), static_cast<size_t>(hi - lo)};
}

std::span<const Atom> State::atoms(PredicateId p, ObjectId first) const {
  const std::uint64_t lo = Atom::firstKey(p) | (std::uint64_t{first} << Atom::argShift(0));
  const std::uint64_t hi = lo + (std::uint64_t{1} << Atom::argShift(0));
  auto b = std::lower_bound(atoms_.begin(), atoms_.end(), Atom{lo});
  auto e = std::lower_bound(b, atoms_.end(), Atom{hi});
  return {atoms_.data() + (b - atoms_.begin()), static_cast<size_t>(e - b)};
}

bool State::holds(Atom a) const { return std::binary_search(atoms_.begin(), atoms_.end(), a); }

}  // namespace lgp::logic
