#include "lgp/search/evaluation.hpp"

#include <cassert>

namespace lgp::search {

namespace {

constexpr std::array<const char*, 6> kStatusNames = {"not requested", "pending",    "running",
                                                     "feasible",      "infeasible", "failed"};

}  // namespace

const char* levelStatusName(LevelStatus s) {
  const auto i = static_cast<size_t>(s);
  return i < kStatusNames.size() ? kStatusNames[i] : "not requested";
}

bool parseLevelStatus(const std::string& name, LevelStatus* s) {
  for (size_t i = 0; i < kStatusNames.size(); ++i) {
    if (name == kStatusNames[i]) {
      *s = static_cast<LevelStatus>(i);
      return true;
    }
  }
  return false;
}

const LevelResult& LevelResults::at(int level) const {
  assert(level >= 1 && level <= kNumLevels);
  return level == 1 ? static_cast<const LevelResult&>(level1) : level == 2 ? level2 : level3;
}

LevelResult& LevelResults::at(int level) {
  assert(level >= 1 && level <= kNumLevels);
  return level == 1 ? static_cast<LevelResult&>(level1) : level == 2 ? level2 : level3;
}

}  // namespace lgp::search
