#include "lgp/search/evaluation_cache.hpp"

#include <cassert>
#include <utility>

namespace lgp::search {

EvaluationCache::EvaluationCache(std::size_t capacity) : capacity_(capacity) {
  assert(capacity > 0);
}

int EvaluationCache::find(const logic::State& state) {
  const auto it = index_.find(state);
  if (it == index_.end()) {
    ++misses_;
    return -1;
  }
  ++hits_;
  return it->second;
}

int EvaluationCache::insertPending(const logic::State& state) {
  if (slots_.size() >= capacity_) return -1;
  const int slot = static_cast<int>(slots_.size());
  const bool inserted = index_.emplace(state, slot).second;
  assert(inserted);
  (void)inserted;
  slots_.emplace_back();
  return slot;
}

void EvaluationCache::fulfil(int slot, Level1Result result) {
  slots_[slot].result = std::move(result);
  slots_[slot].ready = true;
}

void EvaluationCache::clear() {
  index_.clear();
  slots_.clear();
  hits_ = misses_ = 0;
}

}  // namespace lgp::search
