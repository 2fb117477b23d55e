#include "lgp/search/evaluation_log.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace lgp::search {

EvaluationLog::EvaluationLog() { nodes_.emplace_back(); }

void EvaluationLog::addNode(int id, int parent, const logic::GroundAction& action) {
  std::lock_guard<std::mutex> lock(mutex_);
  assert(id == static_cast<int>(nodes_.size()));
  assert(parent >= 0 && parent < id);
  (void)id;
  nodes_.push_back({parent, action});
}

int EvaluationLog::add(EvaluationRecord record) {
  std::lock_guard<std::mutex> lock(mutex_);
  assert(record.leaf >= 0 && record.leaf < static_cast<int>(nodes_.size()));
  records_.push_back(std::move(record));
  return static_cast<int>(records_.size()) - 1;
}

int EvaluationLog::nodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(nodes_.size());
}

int EvaluationLog::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(records_.size());
}

void EvaluationLog::pathLocked(int id, std::vector<logic::GroundAction>& out) const {
  const size_t first = out.size();
  for (int n = id; n > 0; n = nodes_[static_cast<size_t>(n)].parent)
    out.push_back(nodes_[static_cast<size_t>(n)].action);
  std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

EvaluationRecord EvaluationLog::record(int index, std::vector<logic::GroundAction>* actions) const {
  std::lock_guard<std::mutex> lock(mutex_);
  assert(index >= 0 && index < static_cast<int>(records_.size()));
  const EvaluationRecord& r = records_[static_cast<size_t>(index)];
  if (actions) {
    actions->clear();
    actions->reserve(static_cast<size_t>(r.actions()));
    pathLocked(r.leaf, *actions);
    actions->insert(actions->end(), r.rollout.begin(), r.rollout.end());
  }
  return r;
}

std::vector<logic::GroundAction> EvaluationLog::treeActions(int id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  assert(id >= 0 && id < static_cast<int>(nodes_.size()));
  std::vector<logic::GroundAction> out;
  pathLocked(id, out);
  return out;
}

}  // namespace lgp::search
