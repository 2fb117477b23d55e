#include "lgp/optim/gram_assembler.hpp"

#include <algorithm>
#include <cassert>

#include "multiversion.hpp"

namespace lgp::optim {

namespace {

// Position of row i in column j of a compressed upper pattern (rows sorted), or -1.
int findEntry(const SparseHessian& h, int i, int j) {
  const int* rows = h.innerIndexPtr();
  const int* begin = rows + h.outerIndexPtr()[j];
  const int* end = rows + h.outerIndexPtr()[j + 1];
  const int* it = std::lower_bound(begin, end, i);
  return (it != end && *it == i) ? static_cast<int>(it - rows) : -1;
}

template <class M>
void copyPattern(const M& a, std::vector<int>& outer, std::vector<int>& inner) {
  outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
  inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
}

template <class M>
bool samePattern(const M& a, const std::vector<int>& outer, const std::vector<int>& inner) {
  if (!a.isCompressed() || static_cast<size_t>(a.outerSize()) + 1 != outer.size() ||
      static_cast<size_t>(a.nonZeros()) != inner.size())
    return false;
  return std::equal(outer.begin(), outer.end(), a.outerIndexPtr()) &&
         std::equal(inner.begin(), inner.end(), a.innerIndexPtr());
}

}  // namespace

bool GramAssembler::analyze(const SparseJacobian& J, const std::vector<char>& use_row,
                            const SparseHessian* extra) {
  assert(J.isCompressed());
  assert(use_row.size() == static_cast<size_t>(J.rows()));
  const int n = static_cast<int>(J.cols());
  const int m = static_cast<int>(J.rows());
  const int* outer = J.outerIndexPtr();
  const int* inner = J.innerIndexPtr();
  for (int r = 0; r < m; ++r)
    for (int p = outer[r] + 1; p < outer[r + 1]; ++p)
      if (inner[p] <= inner[p - 1]) return false;
  hasExtra_ = extra != nullptr;
  useRow_ = use_row;
  if (extra) {
    assert(extra->isCompressed() && extra->rows() == n && extra->cols() == n);
    copyPattern(*extra, eOuter_, eInner_);
  }
  copyPattern(J, jOuter_, jInner_);

  // Used rows touching each column.
  std::vector<int> col_count(n + 1, 0);
  for (int r = 0; r < m; ++r)
    if (use_row[r])
      for (int p = outer[r]; p < outer[r + 1]; ++p) ++col_count[inner[p] + 1];
  for (int j = 0; j < n; ++j) col_count[j + 1] += col_count[j];
  std::vector<int> col_rows(col_count[n]);
  {
    std::vector<int> fill(col_count.begin(), col_count.end() - 1);
    for (int r = 0; r < m; ++r)
      if (use_row[r])
        for (int p = outer[r]; p < outer[r + 1]; ++p) col_rows[fill[inner[p]]++] = r;
  }

  // Column j of the upper triangle: every i <= j sharing a used row with j, the diagonal, and
  // the upper entries of extra.
  std::vector<int> marker(n, -1);
  std::vector<int> h_outer(n + 1, 0);
  std::vector<int> h_inner;
  h_inner.reserve(static_cast<size_t>(col_count[n]) * 4 + n);
  std::vector<int> column;
  for (int j = 0; j < n; ++j) {
    column.clear();
    column.push_back(j);
    marker[j] = j;
    for (int q = col_count[j]; q < col_count[j + 1]; ++q) {
      const int r = col_rows[q];
      for (int p = outer[r]; p < outer[r + 1] && inner[p] <= j; ++p) {
        const int i = inner[p];
        if (marker[i] != j) {
          marker[i] = j;
          column.push_back(i);
        }
      }
    }
    if (extra) {
      for (SparseHessian::InnerIterator it(*extra, j); it; ++it) {
        const int i = static_cast<int>(it.row());
        if (i <= j && marker[i] != j) {
          marker[i] = j;
          column.push_back(i);
        }
      }
    }
    std::sort(column.begin(), column.end());
    h_inner.insert(h_inner.end(), column.begin(), column.end());
    h_outer[j + 1] = static_cast<int>(h_inner.size());
  }

  pattern_.resize(n, n);
  pattern_.resizeNonZeros(static_cast<Eigen::Index>(h_inner.size()));
  std::copy(h_outer.begin(), h_outer.end(), pattern_.outerIndexPtr());
  std::copy(h_inner.begin(), h_inner.end(), pattern_.innerIndexPtr());
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + h_inner.size(), 0.0);
  assert(pattern_.isCompressed());

  bandwidth_ = 0;
  for (int j = 0; j < n; ++j)
    if (h_outer[j + 1] > h_outer[j]) bandwidth_ = std::max(bandwidth_, j - h_inner[h_outer[j]]);
  setLayout(Layout::kCompressedUpper);
  return true;
}

void GramAssembler::setLayout(Layout layout) {
  layout_ = layout;
  const int n = static_cast<int>(pattern_.cols());
  const int m = static_cast<int>(jOuter_.size()) - 1;
  const int* outer = jOuter_.data();
  const int* inner = jInner_.data();
  valueCount_ = layout_ == Layout::kBandLower ? static_cast<size_t>(n) * (bandwidth_ + 1)
                                              : static_cast<size_t>(pattern_.nonZeros());
  diagonal_.resize(n);
  for (int j = 0; j < n; ++j) diagonal_[j] = position(j, j);

  // Plan. Split each row into runs of consecutive columns. Pairing entry e with a run gives a
  // contiguous stretch of storage: in compressed-upper columns when e is the larger column (all
  // integers between the run's first column and e are rows of column e), in the lower band when
  // e is the smaller one (column e of the band holds rows e, e + 1, ...).
  rowStart_.assign(m + 1, 0);
  segments_.clear();
  // Two passes over the same plan: count the segments, then write them into storage reserved
  // once (a plan of large Jacobians runs to megabytes; growing it by doubling cost copies and
  // page faults on every solve).
  std::vector<std::pair<int, int>> runs;  // [begin, end) entry offsets within the row
  auto plan = [&](auto&& segment) {
    for (int r = 0; r < m; ++r) {
      if (useRow_[r]) {
        const int* cols = inner + outer[r];
        const int len = outer[r + 1] - outer[r];
        runs.clear();
        for (int k = 0; k < len; ++k) {
          if (k == 0 || cols[k] != cols[k - 1] + 1)
            runs.emplace_back(k, k + 1);
          else
            runs.back().second = k + 1;
        }
        for (int e = 0; e < len; ++e) {
          for (const auto& [begin, end] : runs) {
            int first, last;  // entries [first, last) paired with e
            if (layout_ == Layout::kCompressedUpper) {
              first = begin;
              last = std::min(end, e + 1);
            } else {
              first = std::max(begin, e);
              last = end;
            }
            if (first < last) segment(r, e, first, last, cols);
          }
        }
      }
    }
  };
  size_t count = 0;
  plan([&](int, int, int, int, const int*) { ++count; });
  segments_.reserve(count);
  plan([&](int r, int e, int first, int last, const int* cols) {
    const int pos = layout_ == Layout::kCompressedUpper ? position(cols[first], cols[e])
                                                        : position(cols[e], cols[first]);
    segments_.push_back({e, first, last - first, pos});
    rowStart_[r + 1] = static_cast<int>(segments_.size());
  });
  for (int r = 0; r < m; ++r) rowStart_[r + 1] = std::max(rowStart_[r + 1], rowStart_[r]);

  extraPlan_.clear();
  if (hasExtra_) {
    extraPlan_.resize(eInner_.size(), -1);
    for (int j = 0; j < n; ++j)
      for (int p = eOuter_[j]; p < eOuter_[j + 1]; ++p) {
        const int i = eInner_[p];
        if (i <= j) extraPlan_[p] = position(i, j);
      }
  }
}

int GramAssembler::position(int i, int j) const {
  assert(i <= j);
  if (layout_ == Layout::kBandLower) return i * (bandwidth_ + 1) + (j - i);
  return findEntry(pattern_, i, j);
}

bool GramAssembler::matchesJacobian(const SparseJacobian& J) const {
  return samePattern(J, jOuter_, jInner_);
}

bool GramAssembler::matchesExtra(const SparseHessian* extra) const {
  if (!extra) return !hasExtra_;
  return hasExtra_ && samePattern(*extra, eOuter_, eInner_);
}

LGP_MULTIVERSION void GramAssembler::assemble(const SparseJacobian& J, const VecX& w,
                                              const SparseHessian* extra, double* values) const {
  double* __restrict hv = values;
  std::fill(hv, hv + valueCount_, 0.0);
  const double* jv = J.valuePtr();
  const int* outer = J.outerIndexPtr();
  const int m = static_cast<int>(J.rows());
  for (int r = 0; r < m; ++r) {
    const double wr = w[r];
    if (wr == 0.0) continue;
    const double* __restrict v = jv + outer[r];
    for (int s = rowStart_[r]; s < rowStart_[r + 1]; ++s) {
      const Segment& seg = segments_[s];
      const double f = wr * v[seg.fixed];
      double* __restrict out = hv + seg.pos;
      const double* __restrict in = v + seg.first;
      for (int t = 0; t < seg.count; ++t) out[t] += f * in[t];
    }
  }
  if (extra) {
    const double* ev = extra->valuePtr();
    for (size_t p = 0; p < extraPlan_.size(); ++p)
      if (extraPlan_[p] >= 0) hv[extraPlan_[p]] += ev[p];
  }
}

}  // namespace lgp::optim
