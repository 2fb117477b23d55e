#include "lgp/optim/banded_cholesky.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "multiversion.hpp"

namespace lgp::optim {

void BandedCholesky::resize(int n, int bandwidth) {
  assert(n >= 0 && bandwidth >= 0);
  n_ = n;
  b_ = std::min(bandwidth, std::max(n - 1, 0));
  band_.assign(static_cast<size_t>(n_) * (b_ + 1), 0.0);
}

void BandedCholesky::setZero() { std::fill(band_.begin(), band_.end(), 0.0); }

LGP_MULTIVERSION bool BandedCholesky::factorize() {
  const int stride = b_ + 1;
  double* band = band_.data();
  // Right-looking: finish column j, then subtract its outer product from the next b columns.
  // Both operands of the update are contiguous column segments, so the loop vectorizes. (A
  // rank-4 blocked variant measured slower here: the segments are short, ~b/2 on average.)
  for (int j = 0; j < n_; ++j) {
    double* __restrict col = band + static_cast<size_t>(j) * stride;
    const int len = std::min(b_, n_ - 1 - j);
    const double d = col[0];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double l_jj = std::sqrt(d);
    col[0] = l_jj;
    const double inv = 1.0 / l_jj;
    for (int k = 1; k <= len; ++k) col[k] *= inv;
    for (int c = 1; c <= len; ++c) {
      const double l = col[c];
      double* __restrict target = band + static_cast<size_t>(j + c) * stride;
      const double* __restrict source = col + c;
      const int count = len - c + 1;
      for (int k = 0; k < count; ++k) target[k] -= source[k] * l;
    }
  }
  return true;
}

LGP_MULTIVERSION void BandedCholesky::solveInPlace(VecX& b) const {
  assert(b.size() == n_);
  const int stride = b_ + 1;
  const double* band = band_.data();
  double* y = b.data();
  // L y = b
  for (int j = 0; j < n_; ++j) {
    const double* col = band + static_cast<size_t>(j) * stride;
    const int len = std::min(b_, n_ - 1 - j);
    const double yj = y[j] / col[0];
    y[j] = yj;
    for (int k = 1; k <= len; ++k) y[j + k] -= col[k] * yj;
  }
  // L^T x = y
  for (int j = n_ - 1; j >= 0; --j) {
    const double* col = band + static_cast<size_t>(j) * stride;
    const int len = std::min(b_, n_ - 1 - j);
    double s = y[j];
    for (int k = 1; k <= len; ++k) s -= col[k] * y[j + k];
    y[j] = s / col[0];
  }
}

}  // namespace lgp::optim
