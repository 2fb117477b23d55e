// komo::PathProblem: the pattern is built once from the features' row patterns; an evaluation
// runs forward kinematics per slice, then every term instance (term x slice) writes its phi and
// Jacobian entries straight into the compressed Jacobian through a precomputed destination
// map. Nothing is allocated per evaluation once the scratch buffers have grown.
#include "lgp/komo/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lgp/core/timer.hpp"

namespace lgp::komo {

namespace {

double boundingRadius(const geom::Shape& s) {
  switch (s.type) {
    case geom::ShapeType::kSphere:
      return s.size[0];
    case geom::ShapeType::kCapsule:
      return s.size[0] + 0.5 * s.size[1];
    default:
      return s.halfExtents().norm();
  }
}

}  // namespace

struct PathProblem::Impl {
  // One term at one slice.
  struct Instance {
    int t = 0;
    int row = 0;            // first row in phi
    Pattern pattern;        // the feature's rows at this slice
    std::vector<int> dest;  // per pattern entry: index into the Jacobian's values, -1: prefix
  };
  struct TermRows {
    int firstInstance = 0;  // instances of term i: [firstInstance, firstInstance + slices)
    int rows = 0;           // rows of all its instances
  };

  const Path& path;
  int T, nq, m = 0;
  std::vector<optim::TermType> types;
  std::vector<Instance> instances;
  std::vector<TermRows> termRows;
  optim::SparseJacobian pattern;

  VecX prefixQ;
  kin::Data prefixData;
  std::vector<VecX> q;          // per slice
  std::vector<kin::Data> data;  // per slice, of its mode model
  std::shared_ptr<const collision::Model> collisionModel;
  collision::Data collisionData;
  std::vector<std::vector<CollisionPair>> collisionPairs;  // per mode
  Scratch scratch;
  std::vector<double> phiBuf, jacBuf;
  Timing timing;

  explicit Impl(const Path& p) : path(p), T(p.slices()), nq(p.nq()) {
    prefixQ = path.initial();
    prefixData = kin::Data(path.model(0));
    kin::forward(path.model(0), prefixData, prefixQ);
    q.assign(T, VecX::Zero(nq));
    data.reserve(T);
    for (int t = 0; t < T; ++t) data.emplace_back(path.modelAt(t));

    bool needCollision = false;
    for (const Term& term : path.terms()) needCollision |= term.feature->usesCollision();
    if (needCollision) buildCollisionPairs();
    buildPattern();
  }

  // Per mode, the shape pairs a collision feature counts: allowed by the collision model, not
  // excluded in the mode, and not rigidly attached to each other there (equal coordinate sets:
  // no moving joint lies between the two frames, so their distance is constant).
  void buildCollisionPairs() {
    collisionModel = path.collisionModel();
    collisionData = collision::Data(*collisionModel);
    const collision::Model& cm = *collisionModel;
    collisionPairs.resize(path.numModes());
    for (int p = 0; p < path.numModes(); ++p) {
      const kin::Model& km = path.model(p);
      const PairRules& rules = path.pairRules(p);
      for (int a = 0; a < cm.numShapes(); ++a)
        for (int b = a + 1; b < cm.numShapes(); ++b) {
          if (!cm.isPairAllowed(a, b)) continue;
          const int fa = cm.frameOf(a), fb = cm.frameOf(b);
          if (rules.excluded(fa, fb)) continue;
          if (km.dofsOf(fa) == km.dofsOf(fb)) continue;
          CollisionPair pair;
          pair.shapeA = a, pair.shapeB = b, pair.frameA = fa, pair.frameB = fb;
          pair.margin = rules.margin(fa, fb, -1.0);
          pair.radii = boundingRadius(cm.shape(a)) + boundingRadius(cm.shape(b));
          pair.halfA = cm.shape(a).halfExtents();
          pair.halfB = cm.shape(b).halfExtents();
          collisionPairs[p].push_back(pair);
        }
    }
  }

  SliceView view(int order, int t, const double* x) {
    SliceView v;
    v.t = t;
    v.order = order;
    v.nq = nq;
    v.dt = path.dt();
    v.mode = path.modeOf(t);
    for (int j = 0; j <= order; ++j) {
      const int s = t - order + j;
      v.variable[j] = s >= 0;
      v.q[j] = s >= 0 ? (x ? x + static_cast<ptrdiff_t>(s) * nq : q[s].data()) : prefixQ.data();
      v.model[j] = &path.modelAt(s);
      v.data[j] = s >= 0 ? &data[s] : &prefixData;
    }
    if (collisionModel) {
      v.collisionModel = collisionModel.get();
      v.collisionData = &collisionData;
      v.collisionPairs = &collisionPairs[v.mode];
    }
    v.pairs = &path.pairRules(v.mode);
    v.scratch = &scratch;
    return v;
  }

  void buildPattern() {
    std::vector<Eigen::Triplet<double>> triplets;
    int row = 0, nnz = 0;
    const std::vector<Term>& terms = path.terms();
    termRows.resize(terms.size());
    for (size_t i = 0; i < terms.size(); ++i) {
      const Term& term = terms[i];
      const int order = term.feature->order();
      termRows[i].firstInstance = static_cast<int>(instances.size());
      const int firstRow = row;
      for (int t = term.first; t <= term.last; ++t) {
        Instance inst;
        inst.t = t;
        inst.row = row;
        inst.pattern.clear(nq);
        term.feature->pattern(view(order, t, nullptr), inst.pattern);
        const Pattern& p = inst.pattern;
        if (term.target.size() > 1 && term.target.size() != p.rows())
          throw std::invalid_argument("komo::PathProblem: term '" + term.feature->name() +
                                      "' has " + std::to_string(term.target.size()) +
                                      " targets, its feature " + std::to_string(p.rows()) +
                                      " rows at slice " + std::to_string(t));
        inst.dest.assign(p.entries(), -1);
        for (int r = 0; r < p.rows(); ++r, ++row) {
          types.push_back(term.type);
          int previous = -1;
          for (int e = p.rowBegin(r); e < p.rowEnd(r); ++e) {
            const int j = p.cols()[e] / nq, k = p.cols()[e] % nq;
            if (j < 0 || j > order || k < 0 || k >= nq || p.cols()[e] <= previous)
              throw std::invalid_argument("komo::PathProblem: feature '" + term.feature->name() +
                                          "' gave a row pattern that is not ascending within "
                                          "its slices and coordinates");
            previous = p.cols()[e];
            const int s = t - order + j;
            if (s < 0) continue;
            triplets.emplace_back(row, s * nq + k, 0.0);
            inst.dest[e] = nnz++;
          }
        }
        instances.push_back(std::move(inst));
      }
      termRows[i].rows = row - firstRow;
    }
    m = row;
    // Rows ascending, columns ascending within a row: the compressed order is the insertion
    // order, so dest indexes valuePtr directly.
    pattern.resize(m, T * nq);
    pattern.setFromTriplets(triplets.begin(), triplets.end());
    pattern.makeCompressed();
    if (pattern.nonZeros() != nnz)
      throw std::logic_error("komo::PathProblem: pattern has duplicate entries");
  }

  void kinematics(const VecX& x) {
    for (int t = 0; t < T; ++t) {
      q[t] = x.segment(static_cast<Eigen::Index>(t) * nq, nq);
      kin::forward(path.modelAt(t), data[t], q[t]);
    }
  }

  // Evaluates term i over its slices into phi (and the Jacobian values when given).
  void evaluateTerm(size_t i, VecX& phi, double* values) {
    const Term& term = path.terms()[i];
    const Feature& f = *term.feature;
    const int order = f.order();
    const bool collides = f.usesCollision();
    const TermRows& tr = termRows[i];
    for (int n = 0; n <= term.last - term.first; ++n) {
      const Instance& inst = instances[tr.firstInstance + n];
      const Pattern& p = inst.pattern;
      if (static_cast<int>(phiBuf.size()) < p.rows()) phiBuf.resize(p.rows());
      if (static_cast<int>(jacBuf.size()) < p.entries()) jacBuf.resize(p.entries());
      const SliceView v = view(order, inst.t, nullptr);
      if (collides)
        collision::update(*collisionModel, collisionData, path.modelAt(inst.t), data[inst.t]);
      f.evaluate(v, p, phiBuf.data(), values ? jacBuf.data() : nullptr);
      const double s = term.scale;
      const VecX& y = term.target;
      if (y.size() == 0)
        for (int r = 0; r < p.rows(); ++r) phi[inst.row + r] = s * phiBuf[r];
      else
        for (int r = 0; r < p.rows(); ++r)
          phi[inst.row + r] = s * (phiBuf[r] - y[y.size() == 1 ? 0 : r]);
      if (values)
        for (int e = 0; e < p.entries(); ++e)
          if (inst.dest[e] >= 0) values[inst.dest[e]] = s * jacBuf[e];
    }
  }

  void evaluate(const VecX& x, VecX& phi, optim::SparseJacobian* J, bool timed) {
    phi.resize(m);
    if (J && (J->nonZeros() != pattern.nonZeros() || J->rows() != pattern.rows() ||
              J->cols() != pattern.cols()))
      *J = pattern;
    double* values = J ? J->valuePtr() : nullptr;
    Stopwatch watch;
    kinematics(x);
    if (timed) timing.kinematics += watch.seconds();
    for (size_t i = 0; i < path.terms().size(); ++i) {
      watch.reset();
      evaluateTerm(i, phi, values);
      if (timed)
        (path.terms()[i].feature->usesCollision() ? timing.collision : timing.features) +=
            watch.seconds();
    }
    if (timed) ++timing.evaluations;
  }
};

PathProblem::PathProblem(const Path& path) : impl_(std::make_unique<Impl>(path)) {}
PathProblem::~PathProblem() = default;

int PathProblem::dimension() const { return impl_->T * impl_->nq; }
std::vector<optim::TermType> PathProblem::termTypes() const { return impl_->types; }

bool PathProblem::bounds(VecX& lower, VecX& upper) const {
  const Path& p = impl_->path;
  if (!p.jointLimits()) return false;
  const VecX lo = p.model(0).lowerLimits(), hi = p.model(0).upperLimits();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if ((lo.array() == -kInf).all() && (hi.array() == kInf).all()) return false;  // no limits
  lower.resize(dimension());
  upper.resize(dimension());
  for (int t = 0; t < impl_->T; ++t) {
    lower.segment(static_cast<Eigen::Index>(t) * impl_->nq, impl_->nq) = lo;
    upper.segment(static_cast<Eigen::Index>(t) * impl_->nq, impl_->nq) = hi;
  }
  return true;
}

void PathProblem::evaluateSparse(const VecX& x, VecX& phi, optim::SparseJacobian* J) {
  impl_->evaluate(x, phi, J, true);
}

const Path& PathProblem::path() const { return impl_->path; }
const optim::SparseJacobian& PathProblem::pattern() const { return impl_->pattern; }

std::pair<int, int> PathProblem::rows(int term, int t) const {
  const Impl::TermRows& tr = impl_->termRows.at(term);
  const Term& tm = impl_->path.terms()[term];
  if (t < tm.first || t > tm.last) throw std::out_of_range("komo::PathProblem::rows: slice");
  const Impl::Instance& inst = impl_->instances[tr.firstInstance + (t - tm.first)];
  return {inst.row, inst.row + inst.pattern.rows()};
}

std::vector<TermValue> PathProblem::termValues(const VecX& x) {
  VecX phi;
  impl_->evaluate(x, phi, nullptr, false);
  std::vector<TermValue> out;
  const std::vector<Term>& terms = impl_->path.terms();
  for (size_t i = 0; i < terms.size(); ++i) {
    const Term& tm = terms[i];
    TermValue v;
    v.name = tm.feature->name();
    v.type = tm.type;
    v.first = tm.first;
    v.last = tm.last;
    const Impl::TermRows& tr = impl_->termRows[i];
    const int row0 = impl_->instances[tr.firstInstance].row;
    for (int r = row0; r < row0 + tr.rows; ++r) {
      switch (tm.type) {
        case optim::TermType::kSos:
          v.cost += phi[r] * phi[r];
          break;
        case optim::TermType::kF:
          v.cost += phi[r];
          break;
        case optim::TermType::kEq:
          v.violation = std::max(v.violation, std::abs(phi[r]));
          break;
        case optim::TermType::kIneq:
          v.violation = std::max(v.violation, phi[r]);
          break;
      }
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<std::vector<NearPair>> PathProblem::nearPairs(const VecX& x, double margin,
                                                          double within) {
  Impl& I = *impl_;
  std::vector<std::vector<NearPair>> out(static_cast<size_t>(I.T));
  if (!I.collisionModel) return out;
  I.kinematics(x);
  const collision::Model& cm = *I.collisionModel;
  collision::Data& cd = I.collisionData;
  for (int t = 0; t < I.T; ++t) {
    collision::update(cm, cd, I.path.modelAt(t), I.data[t]);
    std::vector<NearPair>& near = out[static_cast<size_t>(t)];
    for (const CollisionPair& pair : I.collisionPairs[I.path.modeOf(t)]) {
      const double m = pair.margin >= 0 ? pair.margin : margin;
      const double reach = m + within;
      // The collision feature's two bounds on the distance from below (collision_feature.cpp).
      const Pose& pa = cd.worldPose(pair.shapeA);
      const Pose& pb = cd.worldPose(pair.shapeB);
      const Vec3 gap = pa.pos - pb.pos;
      if (gap.norm() - pair.radii >= reach) continue;
      const Vec3 extent =
          pa.rotationMatrix().cwiseAbs() * pair.halfA + pb.rotationMatrix().cwiseAbs() * pair.halfB;
      if ((gap.cwiseAbs() - extent).maxCoeff() >= reach) continue;
      NearPair n;
      n.pair = pair;
      n.margin = m;
      const double d = collision::signedDistance(cm, cd, pair.shapeA, pair.shapeB, &n.result);
      if (d < reach) near.push_back(n);
    }
    std::sort(near.begin(), near.end(), [](const NearPair& a, const NearPair& b) {
      return a.result.distance - a.margin < b.result.distance - b.margin;
    });
  }
  return out;
}

const Timing& PathProblem::timing() const { return impl_->timing; }

}  // namespace lgp::komo
