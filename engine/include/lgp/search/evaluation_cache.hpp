#pragma once
// The cache of level-1 results (Level1Result), keyed by the canonical final symbolic state
// (State::hash() and full equality of the sorted atoms): many action sequences reach the same
// structure (placing two pillars in either order, the symmetric variants of place-board-on-2,
// ...), and the structure alone defines the end-space NLP.
//
// An entry may be pending (its evaluation runs on the pool) or ready. The search thread owns the
// cache: lookups and inserts happen only there, workers never touch it, so it takes no lock.

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lgp/logic/state.hpp"
#include "lgp/search/evaluation.hpp"

namespace lgp::search {

class EvaluationCache {
 public:
  /// At most `capacity` entries (> 0); when full, new states are evaluated but not stored.
  explicit EvaluationCache(std::size_t capacity = 100000);

  /// The slot of `state`, or -1 when it has none. Counts a hit or a miss.
  int find(const logic::State& state);
  /// A new pending slot for `state` (which must not be in the cache); -1 when the cache is full.
  int insertPending(const logic::State& state);
  /// Marks a slot ready with its evaluation.
  void fulfil(int slot, Level1Result result);

  /// Drops `state` from the index (an interrupted evaluation: the next lookup misses and solves
  /// it again); its slot stays readable by the jobs that already hold it.
  void forget(const logic::State& state) { index_.erase(state); }

  bool ready(int slot) const { return slots_[slot].ready; }
  const Level1Result& result(int slot) const { return slots_[slot].result; }

  std::size_t size() const { return index_.size(); }  // distinct states stored
  std::size_t capacity() const { return capacity_; }
  std::int64_t hits() const { return hits_; }
  std::int64_t misses() const { return misses_; }
  void clear();

 private:
  struct Slot {
    bool ready = false;
    Level1Result result;
  };
  std::size_t capacity_;
  std::unordered_map<logic::State, int> index_;  // std::hash<State> is State::hash()
  std::vector<Slot> slots_;
  std::int64_t hits_ = 0;
  std::int64_t misses_ = 0;
};

}  // namespace lgp::search
