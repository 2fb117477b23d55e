#pragma once
// Assembles the Gauss-Newton matrix H = sum_r w_r J_r^T J_r (+ a symmetric sparse matrix) into
// storage fixed once. The symbolic phase computes the pattern and a plan: for every Jacobian row
// and each of its entries, the runs of consecutive columns it multiplies land in contiguous
// stretches of H's storage (KOMO rows are such runs: all dofs of one to three time slices). The
// numeric phase is then a short axpy per plan segment, without searching or allocating.

#include <vector>

#include "lgp/optim/problem.hpp"

namespace lgp::optim {

class GramAssembler {
 public:
  /// Where assemble() writes H.
  enum class Layout {
    kCompressedUpper,  // values of pattern() (upper triangle, compressed columns)
    kBandLower,        // BandedCholesky storage of half-bandwidth bandwidth(): A(i, j), i >= j,
                       // at j * (bandwidth() + 1) + (i - j)
  };

  /// Symbolic phase: pattern, bandwidth and a plan for kCompressedUpper. Rows r with
  /// use_row[r] == 0 are left out (and ignored by assemble); `extra` (may be null) adds the
  /// upper triangle of its pattern; the diagonal is always included. J must be compressed with
  /// sorted column indices in each row, as Eigen keeps them (false otherwise).
  bool analyze(const SparseJacobian& J, const std::vector<char>& use_row,
               const SparseHessian* extra);
  /// Re-plans for another storage of the same pattern.
  void setLayout(Layout layout);

  /// True when J (resp. extra) has the pattern analyze() saw, so assemble() may be used.
  bool matchesJacobian(const SparseJacobian& J) const;
  bool matchesExtra(const SparseHessian* extra) const;

  /// Numeric phase: values (valueCount() doubles, in the layout) = sum_{r used} w[r] J_r^T J_r
  /// + upper(extra).
  void assemble(const SparseJacobian& J, const VecX& w, const SparseHessian* extra,
                double* values) const;

  Layout layout() const { return layout_; }
  size_t valueCount() const { return valueCount_; }
  /// Upper-triangular n x n pattern (compressed, values zero), whatever the layout.
  const SparseHessian& pattern() const { return pattern_; }
  /// Position of the diagonal entry (j, j) in the layout.
  const std::vector<int>& diagonalPositions() const { return diagonal_; }
  /// Half-bandwidth: max (j - i) over the pattern.
  int bandwidth() const { return bandwidth_; }

 private:
  int position(int i, int j) const;  // i <= j, in the layout

  // values[pos + t] += w * J(r, fixed) * J(r, first + t), t < count; offsets within row r.
  struct Segment {
    int fixed;
    int first;
    int count;
    int pos;
  };

  Layout layout_ = Layout::kCompressedUpper;
  SparseHessian pattern_;
  size_t valueCount_ = 0;
  std::vector<int> diagonal_;
  int bandwidth_ = 0;
  std::vector<int> rowStart_;  // segments_ of row r: [rowStart_[r], rowStart_[r + 1])
  std::vector<Segment> segments_;
  std::vector<int> extraPlan_;  // position of each stored entry of extra (-1 below diagonal)
  std::vector<int> jOuter_, jInner_, eOuter_, eInner_;  // analysed patterns
  std::vector<char> useRow_;
  bool hasExtra_ = false;
};

}  // namespace lgp::optim
