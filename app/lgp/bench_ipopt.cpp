// optim::Problem as an Ipopt::TNLP. Objective sum f + sum sos^2, constraints eq = 0 and
// ineq <= 0, the problem's box bounds. Exact Hessian of the Lagrangian from the problem's term
// Hessians plus the Gauss-Newton products 2 J_sos^T J_sos (assembled with the engine's
// GramAssembler, the same code our solver uses), in a pattern fixed once per solve.
#include "bench_ipopt.hpp"

#ifdef LGP_HAVE_IPOPT

#include <IpoptConfig.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lgp/core/timer.hpp"
#include "lgp/optim/gram_assembler.hpp"

namespace lgp::app {

namespace {

using Ipopt::Index;
using Ipopt::Number;
using optim::TermType;

constexpr double kIpoptInf = 1e19;  // IPOPT's nlp_lower/upper_bound_inf

const char* statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Ipopt_Error";
  }
}

class ProblemTnlp final : public Ipopt::TNLP {
 public:
  ProblemTnlp(optim::Problem& p, const VecX& x0) : p_(p), x0_(x0) {
    n_ = p_.dimension();
    types_ = p_.termTypes();
    m_ = static_cast<int>(types_.size());
    sparse_ = p_.jacobianFormat() == optim::JacobianFormat::kSparse;
    exact_ = p_.hasTermHessian();
    for (int i = 0; i < m_; ++i)
      if (types_[i] == TermType::kEq || types_[i] == TermType::kIneq) constraints_.push_back(i);
    hasBounds_ = p_.bounds(lo_, hi_);
    if (!hasBounds_) {
      lo_.setConstant(n_, -std::numeric_limits<double>::infinity());
      hi_.setConstant(n_, std::numeric_limits<double>::infinity());
    }
  }

  bool exact() const { return exact_; }
  const VecX& solution() const { return solution_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = static_cast<Index>(constraints_.size());
    index_style = C_STYLE;
    evaluate(x0_.data(), true);
    nnz_jac_g = 0;
    if (sparse_) {
      for (int r : constraints_) nnz_jac_g += js_.outerIndexPtr()[r + 1] - js_.outerIndexPtr()[r];
    } else {
      nnz_jac_g = m * n_;
    }
    nnz_h_lag = 0;
    if (exact_) {
      if (sparse_) {
        // Pattern of 2 J_sos^T J_sos plus the term Hessians (pattern independent of weights).
        std::vector<char> sos(m_);
        for (int i = 0; i < m_; ++i) sos[i] = types_[i] == TermType::kSos;
        p_.termHessianSparse(cacheX_, VecX::Ones(m_), hExtra_);
        hExtra_.makeCompressed();
        if (!assembler_.analyze(js_, sos, &hExtra_)) return false;
        nnz_h_lag = static_cast<Index>(assembler_.valueCount());
      } else {
        nnz_h_lag = n_ * (n_ + 1) / 2;
      }
    }
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(lo_[i]) ? lo_[i] : -kIpoptInf;
      x_u[i] = std::isfinite(hi_[i]) ? hi_[i] : kIpoptInf;
    }
    for (Index c = 0; c < m; ++c) {
      g_l[c] = types_[constraints_[c]] == TermType::kEq ? 0.0 : -kIpoptInf;
      g_u[c] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    std::copy(x0_.data(), x0_.data() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool new_x, Number& obj) override {
    if (!evaluate(x, new_x)) return false;
    obj = 0.0;
    for (int i = 0; i < m_; ++i) {
      if (types_[i] == TermType::kF) obj += phi_[i];
      if (types_[i] == TermType::kSos) obj += phi_[i] * phi_[i];
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad) override {
    if (!evaluate(x, new_x)) return false;
    VecX v = VecX::Zero(m_);
    for (int i = 0; i < m_; ++i) {
      if (types_[i] == TermType::kF) v[i] = 1.0;
      if (types_[i] == TermType::kSos) v[i] = 2.0 * phi_[i];
    }
    Eigen::Map<VecX> g(grad, n);
    if (sparse_)
      g.noalias() = js_.transpose() * v;
    else
      g.noalias() = jd_.transpose() * v;
    return true;
  }

  bool eval_g(Index, const Number* x, bool new_x, Index m, Number* g) override {
    if (!evaluate(x, new_x)) return false;
    for (Index c = 0; c < m; ++c) g[c] = phi_[constraints_[c]];
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index k = 0;
    if (!values) {  // structure
      for (size_t c = 0; c < constraints_.size(); ++c) {
        const int r = constraints_[c];
        if (sparse_) {
          for (int p = js_.outerIndexPtr()[r]; p < js_.outerIndexPtr()[r + 1]; ++p, ++k) {
            rows[k] = static_cast<Index>(c);
            cols[k] = js_.innerIndexPtr()[p];
          }
        } else {
          for (int j = 0; j < n_; ++j, ++k) {
            rows[k] = static_cast<Index>(c);
            cols[k] = j;
          }
        }
      }
      return true;
    }
    if (!evaluate(x, new_x)) return false;
    for (int r : constraints_) {
      if (sparse_) {
        for (int p = js_.outerIndexPtr()[r]; p < js_.outerIndexPtr()[r + 1]; ++p)
          values[k++] = js_.valuePtr()[p];
      } else {
        for (int j = 0; j < n_; ++j) values[k++] = jd_(r, j);
      }
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool new_x, Number obj_factor, Index, const Number* lambda,
              bool, Index, Index* rows, Index* cols, Number* values) override {
    if (!exact_) return false;
    if (!values) {  // structure, lower triangle
      Index k = 0;
      if (sparse_) {
        const optim::SparseHessian& h = assembler_.pattern();
        for (int j = 0; j < n_; ++j)
          for (int p = h.outerIndexPtr()[j]; p < h.outerIndexPtr()[j + 1]; ++p, ++k) {
            rows[k] = j;  // upper entry (i, j) is the lower entry (j, i)
            cols[k] = h.innerIndexPtr()[p];
          }
      } else {
        for (int i = 0; i < n_; ++i)
          for (int j = 0; j <= i; ++j, ++k) {
            rows[k] = i;
            cols[k] = j;
          }
      }
      return true;
    }
    if (!evaluate(x, new_x)) return false;
    // sum_f sigma d2 f + sum_sos sigma (2 J^T J + 2 phi d2 phi) + sum_c lambda_c d2 c
    VecX w = VecX::Zero(m_), w_gn = VecX::Zero(m_);
    for (int i = 0; i < m_; ++i) {
      if (types_[i] == TermType::kF) w[i] = obj_factor;
      if (types_[i] == TermType::kSos) {
        w[i] = 2.0 * obj_factor * phi_[i];
        w_gn[i] = 2.0 * obj_factor;
      }
    }
    for (size_t c = 0; c < constraints_.size(); ++c) w[constraints_[c]] = lambda[c];
    if (sparse_) {
      p_.termHessianSparse(cacheX_, w, hExtra_);
      if (!assembler_.matchesExtra(&hExtra_) || !assembler_.matchesJacobian(js_)) return false;
      assembler_.assemble(js_, w_gn, &hExtra_, values);
    } else {
      p_.termHessian(cacheX_, w, hDense_);
      MatX h = hDense_;
      for (int i = 0; i < m_; ++i)
        if (w_gn[i] != 0.0) h.noalias() += w_gn[i] * jd_.row(i).transpose() * jd_.row(i);
      Index k = 0;
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j <= i; ++j) values[k++] = h(i, j);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_ = Eigen::Map<const VecX>(x, n);
  }

 private:
  // phi and J at x, once per new point (IPOPT asks for f, g and their derivatives separately).
  bool evaluate(const Number* x, bool new_x) {
    if (!new_x && haveCache_) return true;
    cacheX_ = Eigen::Map<const VecX>(x, n_);
    if (sparse_) {
      p_.evaluateSparse(cacheX_, phi_, &js_);
      js_.makeCompressed();
    } else {
      p_.evaluate(cacheX_, phi_, &jd_);
    }
    haveCache_ = phi_.allFinite();
    return haveCache_;
  }

  optim::Problem& p_;
  VecX x0_;
  int n_ = 0, m_ = 0;
  std::vector<TermType> types_;
  std::vector<int> constraints_;  // term index of each IPOPT constraint
  bool sparse_ = false, exact_ = false, hasBounds_ = false;
  VecX lo_, hi_;
  bool haveCache_ = false;
  VecX cacheX_, phi_;
  MatX jd_, hDense_;
  optim::SparseJacobian js_;
  optim::SparseHessian hExtra_;
  optim::GramAssembler assembler_;
  VecX solution_;
};

}  // namespace

struct IpoptSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  IpoptSettings settings;
};

IpoptSolver::IpoptSolver(const IpoptSettings& settings) : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->app = IpoptApplicationFactory();
  auto& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", settings.tolerance);
  o.SetNumericValue("constr_viol_tol", settings.constraintTolerance);
  o.SetIntegerValue("max_iter", settings.maxIterations);
  impl_->app->Initialize();
}

IpoptSolver::~IpoptSolver() = default;

IpoptResult IpoptSolver::solve(optim::Problem& problem, const VecX& x0) {
  Ipopt::SmartPtr<ProblemTnlp> tnlp = new ProblemTnlp(problem, x0);
  IpoptResult r;
  r.hessian = tnlp->exact() ? "exact" : "limited-memory";
  impl_->app->Options()->SetStringValue("hessian_approximation",
                                        tnlp->exact() ? "exact" : "limited-memory");
  Stopwatch clock;
  const Ipopt::ApplicationReturnStatus status =
      impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  r.seconds = clock.seconds();
  r.status = statusName(status);
  r.succeeded = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (Ipopt::IsValid(impl_->app->Statistics()))
    r.iterations = impl_->app->Statistics()->IterationCount();
  r.x = tnlp->solution().size() == x0.size() ? tnlp->solution() : x0;

  // Cost and violation measured the same way as for our solver.
  VecX phi;
  if (problem.jacobianFormat() == optim::JacobianFormat::kSparse)
    problem.evaluateSparse(r.x, phi, nullptr);
  else
    problem.evaluate(r.x, phi, nullptr);
  const auto types = problem.termTypes();
  for (size_t i = 0; i < types.size(); ++i) {
    if (types[i] == TermType::kF) r.cost += phi[i];
    if (types[i] == TermType::kSos) r.cost += phi[i] * phi[i];
    if (types[i] == TermType::kEq) r.maxViolation = std::max(r.maxViolation, std::abs(phi[i]));
    if (types[i] == TermType::kIneq) r.maxViolation = std::max(r.maxViolation, phi[i]);
  }
  VecX lo, hi;
  if (problem.bounds(lo, hi))
    for (int i = 0; i < r.x.size(); ++i)
      r.maxViolation = std::max({r.maxViolation, lo[i] - r.x[i], r.x[i] - hi[i]});
  return r;
}

bool ipoptAvailable() { return true; }
std::string ipoptVersion() { return IPOPT_VERSION; }

}  // namespace lgp::app

#else  // no IPOPT: the bench runs our solver alone

#include <stdexcept>

namespace lgp::app {

struct IpoptSolver::Impl {};
IpoptSolver::IpoptSolver(const IpoptSettings&) {}
IpoptSolver::~IpoptSolver() = default;
IpoptResult IpoptSolver::solve(optim::Problem&, const VecX&) {
  throw std::logic_error("lgp was built without IPOPT");
}
bool ipoptAvailable() { return false; }
std::string ipoptVersion() { return ""; }

}  // namespace lgp::app

#endif
