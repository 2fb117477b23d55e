#include "lgp/optim/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lgp/core/timer.hpp"
#include "newton_system.hpp"

namespace lgp::optim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// One evaluated point: x, phi(x) and the Jacobian in the problem's format.
struct Point {
  VecX x;
  VecX phi;
  MatX jd;
  SparseJacobian js;

  void swap(Point& o) {
    x.swap(o.x);
    phi.swap(o.phi);
    jd.swap(o.jd);
    js.swap(o.js);
  }
};

enum class InnerEnd { kStationary, kStalled, kTerminate };

class Solver {
 public:
  Solver(Problem& problem, const Options& options, Report& report)
      : problem_(problem), opt_(options), rep_(report) {}

  void run(VecX& x, const WarmStart* warm);

 private:
  bool setup(const VecX& x, const WarmStart* warm);
  bool evaluate(Point& p);
  bool analyze();
  bool termHessian(const Point& p);
  InnerEnd inner(int outer, double tolerance);
  bool newtonDirection();
  bool cancelled() const { return opt_.cancel && opt_.cancel->load(std::memory_order_relaxed); }
  void finish(Termination t, std::string message) {
    if (done_) return;
    done_ = true;
    rep_.termination = t;
    rep_.message = std::move(message);
  }

  double cost(const VecX& phi) const;
  double merit(const VecX& phi) const;
  void violations(const VecX& phi, double& eq, double& ineq) const;
  void gradient(const Point& p);  // g_ and gradWeight_ at p
  double projectedGradient() const;

  Problem& problem_;
  const Options& opt_;
  Report& rep_;
  Stopwatch clock_;
  bool done_ = false;

  int n_ = 0, m_ = 0;
  bool sparse_ = false;
  std::vector<TermType> types_;
  bool hasConstraints_ = false;
  bool hasBounds_ = false;
  VecX lo_, hi_;

  VecX lambda_;  // multipliers: eq kappa, ineq lambda >= 0
  double mu_ = 1.0;
  double damping_ = 1.0;
  double radius_ = kInf;  // current bound on |dx|_inf

  Point cur_, trial_;
  detail::NewtonSystem system_;
  std::vector<char> useRow_;  // rows in the Gauss-Newton pattern (all but f)
  bool useHessian_ = false;
  VecX hessianWeight_;
  MatX hessianDense_;
  SparseHessian hessianSparse_;

  VecX gradWeight_;  // d merit / d phi
  VecX gnWeight_;    // Gauss-Newton weight per row
  VecX g_;           // gradient of the merit
  VecX delta_;
  double lastGradient_ = kInf;  // projected gradient where the inner loop stopped
  int tinySteps_ = 0;           // consecutive steps accepted below rounding
  int smallDecreases_ = 0;      // consecutive accepted steps below costTolerance
  std::vector<char> fixed_;
  bool anyFixed_ = false;
};

bool Solver::setup(const VecX& x, const WarmStart* warm) {
  std::string why;
  if (!opt_.IsValid(&why)) {
    finish(Termination::kInvalidInput, "invalid options: " + why);
    return false;
  }
  n_ = problem_.dimension();
  if (n_ < 0) {
    finish(Termination::kInvalidInput, "problem dimension must be >= 0, got " + std::to_string(n_));
    return false;
  }
  if (x.size() != n_) {
    finish(Termination::kInvalidInput, "x has size " + std::to_string(x.size()) +
                                           ", the problem has dimension " + std::to_string(n_));
    return false;
  }
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(x[i])) {
      finish(Termination::kInvalidInput, "start x[" + std::to_string(i) + "] is " + fmt(x[i]));
      return false;
    }
  types_ = problem_.termTypes();
  m_ = static_cast<int>(types_.size());
  sparse_ = problem_.jacobianFormat() == JacobianFormat::kSparse;
  if (!sparse_ &&
      (opt_.linearSolver == LinearSolver::kSparse || opt_.linearSolver == LinearSolver::kBanded)) {
    finish(Termination::kInvalidInput,
           "linearSolver " + std::string(linearSolverName(opt_.linearSolver)) +
               " needs a problem with a sparse Jacobian (jacobianFormat() kSparse)");
    return false;
  }
  hasConstraints_ = std::any_of(types_.begin(), types_.end(), [](TermType t) {
    return t == TermType::kEq || t == TermType::kIneq;
  });
  const bool has_f =
      std::any_of(types_.begin(), types_.end(), [](TermType t) { return t == TermType::kF; });

  hasBounds_ = problem_.bounds(lo_, hi_);
  if (hasBounds_) {
    if (lo_.size() != n_ || hi_.size() != n_) {
      finish(Termination::kInvalidInput, "bounds have sizes " + std::to_string(lo_.size()) +
                                             " and " + std::to_string(hi_.size()) + ", expected " +
                                             std::to_string(n_));
      return false;
    }
    for (int i = 0; i < n_; ++i)
      if (!(lo_[i] <= hi_[i])) {
        finish(Termination::kInvalidInput, "bounds of x[" + std::to_string(i) + "]: lower " +
                                               fmt(lo_[i]) + " > upper " + fmt(hi_[i]));
        return false;
      }
  } else {
    lo_.setConstant(n_, -kInf);
    hi_.setConstant(n_, kInf);
  }

  lambda_.setZero(m_);
  mu_ = opt_.muInit;
  if (warm) {
    if (warm->multipliers.size() != 0 && warm->multipliers.size() != m_) {
      finish(Termination::kInvalidInput, "warm-start multipliers have size " +
                                             std::to_string(warm->multipliers.size()) +
                                             ", the problem has " + std::to_string(m_) + " terms");
      return false;
    }
    for (int i = 0; i < warm->multipliers.size(); ++i) {
      const double v = warm->multipliers[i];
      if (!std::isfinite(v)) continue;
      if (types_[i] == TermType::kEq) lambda_[i] = v;
      if (types_[i] == TermType::kIneq) lambda_[i] = std::max(0.0, v);
    }
    if (warm->mu > 0.0) mu_ = std::min(warm->mu, opt_.muMax);
  }
  damping_ = std::max(opt_.damping, opt_.dampingMin);
  radius_ = opt_.maxStep > 0.0 ? opt_.maxStep : kInf;

  useRow_.resize(m_);
  for (int i = 0; i < m_; ++i) useRow_[i] = types_[i] != TermType::kF;
  useHessian_ = problem_.hasTermHessian() && (has_f || opt_.useTermHessians);
  rep_.usedTermHessian = useHessian_;
  hessianWeight_.setZero(m_);
  gradWeight_.setZero(m_);
  gnWeight_.setZero(m_);
  g_.setZero(n_);
  delta_.setZero(n_);
  fixed_.assign(n_, 0);

  cur_.x = x.cwiseMax(lo_).cwiseMin(hi_);  // start inside the box
  trial_.x = cur_.x;
  if (!evaluate(cur_)) return false;
  if (!sparse_) {
    system_.setupDense(n_);
    rep_.linearSolver = LinearSolver::kDense;
    return true;
  }
  return analyze();
}

// Symbolic phase of a sparse problem: Newton-matrix pattern, bandwidth, path, ordering.
bool Solver::analyze() {
  const SparseHessian* extra = nullptr;
  if (useHessian_) {
    gradient(cur_);
    if (!termHessian(cur_)) return false;
    extra = &hessianSparse_;
  }
  Stopwatch sw;
  const bool ok =
      system_.setupSparse(cur_.js, useRow_, extra, opt_.linearSolver, opt_.bandedFillRatio);
  rep_.secondsLinear += sw.seconds();
  if (!ok) {
    finish(Termination::kInvalidInput,
           "the sparse Jacobian's column indices are not sorted within each row");
    return false;
  }
  ++rep_.symbolicAnalyses;
  rep_.linearSolver = system_.kind();
  rep_.bandwidth = system_.bandwidth();
  return true;
}

bool Solver::evaluate(Point& p) {
  if (rep_.evaluations >= opt_.maxEvaluations) {
    finish(Termination::kMaxIterations,
           "evaluation limit " + std::to_string(opt_.maxEvaluations) + " reached");
    return false;
  }
  Stopwatch sw;
  if (sparse_) {
    problem_.evaluateSparse(p.x, p.phi, &p.js);
    if (!p.js.isCompressed()) p.js.makeCompressed();
  } else {
    problem_.evaluate(p.x, p.phi, &p.jd);
  }
  rep_.secondsEvaluate += sw.seconds();
  ++rep_.evaluations;
  const Eigen::Index rows = sparse_ ? p.js.rows() : p.jd.rows();
  const Eigen::Index cols = sparse_ ? p.js.cols() : p.jd.cols();
  if (p.phi.size() != m_ || rows != m_ || cols != n_) {
    finish(Termination::kInvalidInput,
           "evaluate returned " + std::to_string(p.phi.size()) + " terms and a " +
               std::to_string(rows) + "x" + std::to_string(cols) + " Jacobian; termTypes() has " +
               std::to_string(m_) + " terms, dimension " + std::to_string(n_));
    return false;
  }
  auto bad = [&](int term, const std::string& what) {
    finish(Termination::kNumericalFailure,
           "term " + std::to_string(term) + " (" + std::string(termTypeName(types_[term])) + ") " +
               what + " at evaluation " + std::to_string(rep_.evaluations));
    return false;
  };
  for (int i = 0; i < m_; ++i)
    if (!std::isfinite(p.phi[i])) return bad(i, "is " + fmt(p.phi[i]));
  if (sparse_) {
    const double* v = p.js.valuePtr();
    for (int r = 0; r < m_; ++r)
      for (int k = p.js.outerIndexPtr()[r]; k < p.js.outerIndexPtr()[r + 1]; ++k)
        if (!std::isfinite(v[k]))
          return bad(r, "has a non-finite Jacobian entry (column " +
                            std::to_string(p.js.innerIndexPtr()[k]) + ")");
  } else if (!p.jd.allFinite()) {
    for (int r = 0; r < m_; ++r)
      for (int c = 0; c < n_; ++c)
        if (!std::isfinite(p.jd(r, c)))
          return bad(r, "has a non-finite Jacobian entry (column " + std::to_string(c) + ")");
  }
  return true;
}

// Second derivatives weighted for the current multipliers (gradWeight_ must be current): with
// d merit / d phi_i as weights, the Gauss-Newton products plus this sum are the exact Hessian of
// the augmented Lagrangian (f terms: weight 1; sos: 2 phi; eq: kappa + 2 mu h; ineq: the PHR
// multiplier estimate max(0, lambda + 2 mu g)).
bool Solver::termHessian(const Point& p) {
  for (int i = 0; i < m_; ++i) {
    switch (types_[i]) {
      case TermType::kF:
        hessianWeight_[i] = 1.0;
        break;
      default:
        hessianWeight_[i] = opt_.useTermHessians ? gradWeight_[i] : 0.0;
    }
  }
  Stopwatch sw;
  bool finite;
  if (sparse_) {
    problem_.termHessianSparse(p.x, hessianWeight_, hessianSparse_);
    if (!hessianSparse_.isCompressed()) hessianSparse_.makeCompressed();
    finite = hessianSparse_.rows() == n_ && hessianSparse_.cols() == n_ &&
             std::all_of(hessianSparse_.valuePtr(),
                         hessianSparse_.valuePtr() + hessianSparse_.nonZeros(),
                         [](double v) { return std::isfinite(v); });
  } else {
    problem_.termHessian(p.x, hessianWeight_, hessianDense_);
    finite = hessianDense_.rows() == n_ && hessianDense_.cols() == n_ && hessianDense_.allFinite();
  }
  rep_.secondsEvaluate += sw.seconds();
  if (!finite) {
    finish(Termination::kNumericalFailure,
           "termHessian returned a non-finite entry or a matrix that is not " + std::to_string(n_) +
               "x" + std::to_string(n_) + " at evaluation " + std::to_string(rep_.evaluations));
    return false;
  }
  return true;
}

double Solver::cost(const VecX& phi) const {
  double c = 0.0;
  for (int i = 0; i < m_; ++i) {
    if (types_[i] == TermType::kF) c += phi[i];
    if (types_[i] == TermType::kSos) c += phi[i] * phi[i];
  }
  return c;
}

// Augmented Lagrangian: cost + sum_eq (kappa h + mu h^2) + sum_ineq psi(g), with the smooth
// Powell-Hestenes-Rockafellar term psi = lambda g + mu g^2 where lambda + 2 mu g > 0, else
// -lambda^2 / (4 mu). Its gradient weights are the first-order multiplier estimates.
double Solver::merit(const VecX& phi) const {
  double l = 0.0;
  for (int i = 0; i < m_; ++i) {
    const double v = phi[i];
    switch (types_[i]) {
      case TermType::kF:
        l += v;
        break;
      case TermType::kSos:
        l += v * v;
        break;
      case TermType::kEq:
        l += lambda_[i] * v + mu_ * v * v;
        break;
      case TermType::kIneq:
        l += (lambda_[i] + 2.0 * mu_ * v > 0.0) ? lambda_[i] * v + mu_ * v * v
                                                : -lambda_[i] * lambda_[i] / (4.0 * mu_);
        break;
    }
  }
  return l;
}

void Solver::violations(const VecX& phi, double& eq, double& ineq) const {
  eq = 0.0;
  ineq = 0.0;
  for (int i = 0; i < m_; ++i) {
    if (types_[i] == TermType::kEq) eq = std::max(eq, std::abs(phi[i]));
    if (types_[i] == TermType::kIneq) ineq = std::max(ineq, phi[i]);
  }
}

void Solver::gradient(const Point& p) {
  for (int i = 0; i < m_; ++i) {
    const double v = p.phi[i];
    switch (types_[i]) {
      case TermType::kF:
        gradWeight_[i] = 1.0;
        gnWeight_[i] = 0.0;
        break;
      case TermType::kSos:
        gradWeight_[i] = 2.0 * v;
        gnWeight_[i] = 2.0;
        break;
      case TermType::kEq:
        gradWeight_[i] = lambda_[i] + 2.0 * mu_ * v;
        gnWeight_[i] = 2.0 * mu_;
        break;
      case TermType::kIneq: {
        const double t = lambda_[i] + 2.0 * mu_ * v;
        gradWeight_[i] = std::max(0.0, t);
        gnWeight_[i] = t > 0.0 ? 2.0 * mu_ : 0.0;
        break;
      }
    }
  }
  if (sparse_)
    g_.noalias() = p.js.transpose() * gradWeight_;
  else
    g_.noalias() = p.jd.transpose() * gradWeight_;
}

double Solver::projectedGradient() const {
  if (!hasBounds_) return g_.lpNorm<Eigen::Infinity>();
  double pg = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double xi = cur_.x[i];
    pg = std::max(pg, std::abs(xi - std::clamp(xi - g_[i], lo_[i], hi_[i])));
  }
  return pg;
}

// Solves (H + damping I) delta = -g on the free variables (projected Newton: a variable on a
// bound whose gradient pushes it outward is held fixed), raising the damping until the matrix
// is positive definite.
bool Solver::newtonDirection() {
  Stopwatch sw;
  if (useHessian_ && !termHessian(cur_)) return false;
  const bool with_hessian = useHessian_;
  auto assemble = [&] {
    const SparseHessian* extra = with_hessian ? &hessianSparse_ : nullptr;
    if (sparse_) {
      if (system_.needsSetup(cur_.js, extra) && !analyze()) return false;
      system_.assembleSparse(cur_.js, gnWeight_, extra);
    } else {
      system_.assembleDense(cur_.jd, gnWeight_, with_hessian ? &hessianDense_ : nullptr);
    }
    return true;
  };
  if (!assemble()) return false;
  anyFixed_ = false;
  VecX& rhs = trial_.x;  // scratch, overwritten by the line search anyway
  rhs = -g_;
  if (hasBounds_) {
    for (int i = 0; i < n_; ++i) {
      const double x = cur_.x[i];
      const bool at_lo = x <= lo_[i] + 1e-12 * (1.0 + std::abs(lo_[i])) && g_[i] > 0.0;
      const bool at_hi = x >= hi_[i] - 1e-12 * (1.0 + std::abs(hi_[i])) && g_[i] < 0.0;
      fixed_[i] = at_lo || at_hi;
      if (fixed_[i]) {
        rhs[i] = 0.0;
        anyFixed_ = true;
      }
    }
  }
  double scale = -1.0;
  for (;;) {
    ++rep_.factorizations;
    if (system_.solve(damping_, fixed_, anyFixed_, rhs, delta_)) break;
    if (scale < 0.0) scale = std::max(1.0, system_.maxDiagonal());
    // Just enough damping for definiteness: x4 per retry (x10 overshoots and slows the next
    // steps; x2 costs more factorizations for the same iterations).
    damping_ = std::max(4.0 * damping_, 1e-6 * scale);
    if (damping_ > opt_.dampingMax) {
      rep_.secondsLinear += sw.seconds();
      finish(Termination::kNumericalFailure,
             "Newton matrix not positive definite even with damping " + fmt(opt_.dampingMax));
      return false;
    }
  }
  rep_.secondsLinear += sw.seconds();
  return true;
}

// Newton iterations on the augmented Lagrangian for fixed multipliers and mu, until its
// projected gradient is at most `tolerance` (or a full step is negligible).
InnerEnd Solver::inner(int outer, double tolerance) {
  smallDecreases_ = 0;
  for (;;) {
    const double merit_now = merit(cur_.phi);
    gradient(cur_);
    const double pg = projectedGradient();
    lastGradient_ = pg;
    if (pg <= tolerance) return InnerEnd::kStationary;
    if (rep_.iterations >= opt_.maxIterations) {
      finish(Termination::kMaxIterations,
             "iteration limit " + std::to_string(opt_.maxIterations) + " reached");
      return InnerEnd::kTerminate;
    }
    if (cancelled()) {
      finish(Termination::kCancelled, "cancel flag set");
      return InnerEnd::kTerminate;
    }
    if (!newtonDirection()) return InnerEnd::kTerminate;
    const double used_damping = damping_;

    // Quadratic model along delta: (H + damping I) delta = -g on the free variables gives
    // delta' H delta = -g' delta - damping |delta|^2, so the predicted decrease of a step
    // alpha * delta is -alpha g' delta - alpha^2 / 2 delta' H delta.
    const double full = delta_.lpNorm<Eigen::Infinity>();
    const bool capped = full > radius_;
    if (capped) delta_ *= radius_ / full;
    const double g_delta = g_.dot(delta_);
    const double d_h_d = -g_delta - used_damping * delta_.squaredNorm();

    // Below rounding: a step whose predicted decrease the merit cannot resolve is judged by
    // the gradient instead (Newton still halves its digits); allowed a few times in a row.
    const double predicted_full = -g_delta - 0.5 * d_h_d;
    const bool below_rounding = predicted_full <= 100.0 * std::numeric_limits<double>::epsilon() *
                                                      std::max(1.0, std::abs(merit_now)) &&
                                tinySteps_ < 3;

    // Backtracking along the projected path P(x + alpha delta), Armijo with wolfe.
    double alpha = 1.0;
    bool accepted = false;
    double actual = 0.0;
    for (int ls = 0; ls < opt_.maxLineSearchSteps; ++ls, alpha *= opt_.stepDecrease) {
      if (ls > 0 && cancelled()) {
        finish(Termination::kCancelled, "cancel flag set");
        return InnerEnd::kTerminate;
      }
      trial_.x = (cur_.x + alpha * delta_).cwiseMax(lo_).cwiseMin(hi_);
      const double slope = g_.dot(trial_.x - cur_.x);
      if (!(slope < 0.0)) continue;
      if (!evaluate(trial_)) return InnerEnd::kTerminate;
      actual = merit_now - merit(trial_.phi);
      if (actual >= -opt_.wolfe * slope || below_rounding) {
        accepted = true;
        break;
      }
    }
    tinySteps_ = accepted && below_rounding ? tinySteps_ + 1 : 0;
    smallDecreases_ = accepted && actual < opt_.costTolerance * (1.0 + std::abs(merit_now))
                          ? smallDecreases_ + 1
                          : 0;

    // Levenberg-Marquardt damping from the gain ratio actual / predicted decrease (Nielsen's
    // rule); the step bound grows after good full steps that hit it and shrinks on failure.
    double step = 0.0;
    if (accepted) {
      step = (trial_.x - cur_.x).lpNorm<Eigen::Infinity>();
      cur_.swap(trial_);
      const double predicted = -alpha * g_delta - 0.5 * alpha * alpha * d_h_d;
      // rho < 0 only for steps taken below rounding, where it is noise: Nielsen's factor is
      // meant for rho in [0, 1] (x2 .. x1/3) and explodes for negative rho.
      const double rho = predicted > 0.0 ? std::max(0.0, actual / predicted) : 0.0;
      if (below_rounding) {
        // keep the damping: the model could not be judged
      } else if (alpha == 1.0) {
        const double t = 2.0 * rho - 1.0;
        damping_ *= std::max(1.0 / 3.0, 1.0 - t * t * t);
        if (capped && rho > 0.75) radius_ *= opt_.stepIncrease;
      } else {
        damping_ *= 2.0;
      }
      damping_ = std::clamp(damping_, opt_.dampingMin, opt_.dampingMax);
    } else {
      damping_ *= 10.0;
      radius_ = std::max(radius_ * opt_.stepDecrease, 1e-12);
    }

    IterationRecord rec;
    rec.iteration = rep_.iterations;
    rec.outer = outer;
    rec.cost = cost(cur_.phi);
    rec.merit = merit(cur_.phi);
    violations(cur_.phi, rec.maxEqViolation, rec.maxIneqViolation);
    rec.gradient = pg;
    rec.mu = mu_;
    rec.damping = used_damping;
    rec.alpha = accepted ? alpha : 0.0;
    rec.step = step;
    rec.evaluations = rep_.evaluations;
    rec.seconds = clock_.seconds();
    ++rep_.iterations;
    if (opt_.recordTrace) rep_.trace.push_back(rec);
    if (opt_.recordIterates) rep_.iterates.push_back(cur_.x);
    if (opt_.callback) {
      const CallbackResult r = opt_.callback(rec);
      if (r == CallbackResult::kStop) {
        finish(Termination::kStopped, "callback asked to stop");
        return InnerEnd::kTerminate;
      }
      if (r == CallbackResult::kCancel) {
        finish(Termination::kCancelled, "callback cancelled");
        return InnerEnd::kTerminate;
      }
    }
    if (!accepted && damping_ > opt_.dampingMax) {
      damping_ = std::max(opt_.damping, opt_.dampingMin);  // fresh start for the next outer
      return InnerEnd::kStalled;
    }
    if (accepted && alpha == 1.0 && !capped &&
        step <= opt_.stepTolerance * (1.0 + cur_.x.lpNorm<Eigen::Infinity>())) {
      lastGradient_ = 0.0;  // as stationary as the step tolerance can tell
      return InnerEnd::kStationary;
    }
    if (smallDecreases_ >= opt_.costStallSteps) {
      smallDecreases_ = 0;
      lastGradient_ = 0.0;  // as stationary as the cost tolerance can tell
      return InnerEnd::kStationary;
    }
  }
}

void Solver::run(VecX& x, const WarmStart* warm) {
  if (!setup(x, warm)) {
    rep_.seconds = clock_.seconds();
    if (rep_.termination == Termination::kInvalidInput) return;
    x = cur_.x;
    return;
  }
  if (opt_.recordTrace) rep_.trace.reserve(64);
  const double tol = opt_.constraintTolerance;
  const double gtol = opt_.gradientTolerance;
  // Inexact inner solves while the constraints are far from satisfied: the tolerance starts at
  // 1e-2 and follows the violation down (at least 10x per outer iteration) to gradientTolerance.
  // Solving the early inner problems exactly is wasted: their multipliers are still wrong.
  double inner_tolerance = hasConstraints_ ? std::max(gtol, 1e-2) : gtol;
  double previous_violation = kInf;
  int stall = 0;
  VecX updated(m_);
  for (int outer = 0;; ++outer) {
    const InnerEnd end = inner(outer, inner_tolerance);
    if (end == InnerEnd::kTerminate) break;
    const bool stationary = end == InnerEnd::kStalled || lastGradient_ <= gtol;
    if (!hasConstraints_) {
      finish(Termination::kConverged,
             end == InnerEnd::kStalled ? "no further decrease possible" : "");
      break;
    }
    // Multiplier update: kappa += 2 mu h, lambda = max(0, lambda + 2 mu g). Converged when
    // feasible and every inequality with a positive new multiplier is active (complementarity).
    double eq = 0.0, ineq = 0.0, complementarity = 0.0;
    for (int i = 0; i < m_; ++i) {
      const double v = cur_.phi[i];
      if (types_[i] == TermType::kEq) {
        updated[i] = lambda_[i] + 2.0 * mu_ * v;
        eq = std::max(eq, std::abs(v));
      } else if (types_[i] == TermType::kIneq) {
        updated[i] = std::max(0.0, lambda_[i] + 2.0 * mu_ * v);
        ineq = std::max(ineq, v);
        if (updated[i] > 0.0) complementarity = std::max(complementarity, std::abs(v));
      } else {
        updated[i] = 0.0;
      }
    }
    lambda_ = updated;
    const bool feasible = eq <= tol && ineq <= tol && complementarity <= tol;
    if (feasible && stationary) {
      finish(Termination::kConverged, "");
      break;
    }
    ++rep_.outerIterations;
    if (rep_.outerIterations >= opt_.maxOuterIterations) {
      finish(Termination::kMaxIterations,
             "outer iteration limit " + std::to_string(opt_.maxOuterIterations) + " reached");
      break;
    }
    if (feasible) {  // only the inner accuracy is missing: tighten it, keep mu
      inner_tolerance = gtol;
      continue;
    }
    const double violation = std::max({eq, ineq, complementarity});
    inner_tolerance = std::max(gtol, std::min(0.1 * inner_tolerance, violation));
    // The multipliers alone shrink the violation at a linear rate; raise mu only when that rate
    // is too slow (muProgress = 0: every outer iteration, as rai does).
    const bool raise = !(violation <= opt_.muProgress * previous_violation);  // also at first
    // Infeasible: the violation did not fall by 1% in consecutive outer iterations although mu
    // kept rising (125x over three with the defaults) or sat at muMax. On a feasible problem
    // the penalty alone shrinks it like 1 / mu. Only converged inner solves count: a stuck inner
    // loop says nothing about the constraints.
    if (end == InnerEnd::kStationary && (raise || mu_ >= opt_.muMax)) {
      stall = violation > 0.99 * previous_violation ? stall + 1 : 0;
      if (stall >= opt_.infeasibleStallIterations) {
        finish(Termination::kInfeasible, "constraint violation stalled at " + fmt(violation) +
                                             " for " + std::to_string(stall) +
                                             " outer iterations while mu rose to " + fmt(mu_));
        break;
      }
    }
    if (raise) mu_ = std::min(mu_ * opt_.muIncrease, opt_.muMax);
    previous_violation = violation;
  }
  x = cur_.x;
  rep_.cost = cost(cur_.phi);
  violations(cur_.phi, rep_.maxEqViolation, rep_.maxIneqViolation);
  rep_.multipliers = lambda_;
  rep_.mu = mu_;
  rep_.seconds = clock_.seconds();
}

}  // namespace

void solve(Problem& problem, const Options& options, VecX& x, Report* report,
           const WarmStart* warm_start) {
  Report local;
  Report& rep = report ? *report : local;
  rep = Report();
  Solver(problem, options, rep).run(x, warm_start);
}

}  // namespace lgp::optim
