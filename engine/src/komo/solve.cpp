// komo::solve around optim::solve, the keyframe interpolation and the frame poses of a path.
#include "lgp/komo/solve.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "lgp/core/timer.hpp"
#include "lgp/optim/solver.hpp"

namespace lgp::komo {

optim::Options defaultSolverOptions() {
  optim::Options o;
  o.constraintTolerance = 1e-4;
  o.costTolerance = 1e-5;
  return o;
}

bool Options::IsValid(std::string* why) const { return solver.IsValid(why); }

double Report::maxViolation() const {
  double v = 0.0;
  for (const TermValue& t : terms) v = std::max(v, t.violation);
  return v;
}

std::string Report::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                " | %d variables, %d rows, %d nonzeros | kinematics %.3f s, collision %.3f s, "
                "features %.3f s, linear algebra %.3f s",
                variables, rows, nonZeros, timing.kinematics, timing.collision, timing.features,
                solver.secondsLinear);
  return solver.summary() + buf;
}

void solve(const Path& path, const Options& options, VecX& x, Report* report) {
  Stopwatch watch;
  Report local;
  Report& r = report ? *report : local;
  r = Report();
  std::string why;
  if (!options.IsValid(&why) || x.size() != path.dimension()) {
    r.solver.termination = optim::Termination::kInvalidInput;
    r.solver.message = !why.empty()
                           ? why
                           : "x has " + std::to_string(x.size()) + " entries, the path needs " +
                                 std::to_string(path.dimension());
    r.seconds = watch.seconds();
    return;
  }
  PathProblem problem(path);
  r.variables = problem.dimension();
  r.rows = static_cast<int>(problem.pattern().rows());
  r.nonZeros = static_cast<int>(problem.pattern().nonZeros());
  optim::solve(problem, options.solver, x, &r.solver);
  r.timing = problem.timing();
  if (x.allFinite()) r.terms = problem.termValues(x);
  r.seconds = watch.seconds();
}

namespace {

void renormalizeQuaternions(const kin::Model& m, double* q) {
  for (const kin::Frame& f : m.frames()) {
    int k = -1;
    if (f.joint.type == kin::JointType::kBall) k = f.joint.qIndex;
    if (f.joint.type == kin::JointType::kFree) k = f.joint.qIndex + 3;
    if (k < 0) continue;
    Eigen::Map<Vec4> v(q + k);
    const double n = v.norm();
    if (n > 1e-12)
      v /= n;
    else
      v = Vec4(1, 0, 0, 0);
  }
}

}  // namespace

VecX interpolate(const Path& path, const std::vector<Keyframe>& keyframes) {
  const int T = path.slices(), nq = path.nq();
  int previousSlice = -1;
  for (const Keyframe& k : keyframes) {
    if (k.slice <= previousSlice || k.slice >= T)
      throw std::invalid_argument("komo::interpolate: keyframe slices must ascend within 0.." +
                                  std::to_string(T - 1));
    if (k.q.size() != nq)
      throw std::invalid_argument("komo::interpolate: keyframe has " + std::to_string(k.q.size()) +
                                  " entries, nq is " + std::to_string(nq));
    previousSlice = k.slice;
  }
  VecX x(static_cast<Eigen::Index>(T) * nq);
  int from = -1;
  VecX a = path.initial();
  size_t next = 0;
  for (int t = 0; t < T; ++t) {
    while (next < keyframes.size() && keyframes[next].slice < t) {
      from = keyframes[next].slice;
      a = keyframes[next].q;
      ++next;
    }
    auto slice = x.segment(static_cast<Eigen::Index>(t) * nq, nq);
    if (next < keyframes.size()) {
      const Keyframe& b = keyframes[next];
      const double s = static_cast<double>(t - from) / (b.slice - from);
      slice = (1.0 - s) * a + s * b.q;
    } else {
      slice = a;
    }
    renormalizeQuaternions(path.modelAt(t), slice.data());
  }
  return x;
}

std::vector<std::vector<Pose>> framePoses(const Path& path, const VecX& x,
                                          const std::vector<int>& frames) {
  if (x.size() != path.dimension())
    throw std::invalid_argument("komo::framePoses: x has the wrong size");
  const int nq = path.nq();
  std::vector<std::vector<Pose>> out(path.slices());
  kin::Data data;
  VecX q(nq);
  for (int t = 0; t < path.slices(); ++t) {
    const kin::Model& m = path.modelAt(t);
    for (int f : frames)
      if (f < 0 || f >= m.numFrames())
        throw std::invalid_argument("komo::framePoses: frame outside the model");
    q = x.segment(static_cast<Eigen::Index>(t) * nq, nq);
    kin::forward(m, data, q);
    out[t].reserve(frames.size());
    for (int f : frames) out[t].push_back(data.pose[f]);
  }
  return out;
}

}  // namespace lgp::komo
