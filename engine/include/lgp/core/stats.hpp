#pragma once
// Small statistics of timing samples: the benchmarks and the search's counters report medians.

#include <vector>

namespace lgp {

/// Median of the samples (the mean of the two middle ones for an even count); 0 when empty.
/// Takes a copy: it partially reorders it (O(n)).
double median(std::vector<double> samples);

}  // namespace lgp
