#include "lgp/core/stats.hpp"

#include <algorithm>
#include <cstddef>

namespace lgp {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t k = v.size() / 2;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2) return *mid;
  // Even count: the lower middle is the largest of the first half.
  return 0.5 * (*std::max_element(v.begin(), mid) + *mid);
}

}  // namespace lgp
