// komo::Path: modes validated against mode 0 (the switch representation of docs/komo.md),
// per-mode pair rules, terms.
#include "lgp/komo/path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lgp::komo {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("komo::Path: " + what);
}

bool samePose(const Pose& a, const Pose& b) {
  return a.pos == b.pos && (a.rot.coeffs() == b.rot.coeffs() || a.rot.coeffs() == -b.rot.coeffs());
}

// Meshes are the same when shared or equal vertex for vertex (a scene loaded twice).
bool sameMesh(const std::shared_ptr<const geom::TriangleMesh>& a,
              const std::shared_ptr<const geom::TriangleMesh>& b) {
  if (a == b) return true;
  return a && b && a->vertices == b->vertices && a->triangles == b->triangles;
}

bool sameShape(const kin::ShapeInstance& a, const kin::ShapeInstance& b) {
  return a.shape.type == b.shape.type && a.shape.size == b.shape.size &&
         sameMesh(a.shape.mesh, b.shape.mesh) && samePose(a.local, b.local);
}

// The mode invariant: same frames, shapes, joints and layout; only Fixed frames may change
// parent and origin.
void checkSameLayout(const kin::Model& m0, const kin::Model& m, int mode) {
  const std::string where = "mode " + std::to_string(mode) + ": ";
  if (m.numFrames() != m0.numFrames())
    fail(where + "has " + std::to_string(m.numFrames()) + " frames, mode 0 has " +
         std::to_string(m0.numFrames()));
  if (m.nq() != m0.nq())
    fail(where + "has nq = " + std::to_string(m.nq()) + ", mode 0 has " + std::to_string(m0.nq()));
  for (int i = 0; i < m.numFrames(); ++i) {
    const kin::Frame& a = m0.frame(i);
    const kin::Frame& b = m.frame(i);
    const std::string f = where + "frame " + std::to_string(i) + " ('" + b.name + "') ";
    if (a.name != b.name) fail(f + "is named '" + a.name + "' in mode 0");
    if (a.shapes.size() != b.shapes.size()) fail(f + "has other shapes than in mode 0");
    for (size_t s = 0; s < a.shapes.size(); ++s)
      if (!sameShape(a.shapes[s], b.shapes[s])) fail(f + "has other shapes than in mode 0");
    const kin::Joint& ja = a.joint;
    const kin::Joint& jb = b.joint;
    if (ja.type != jb.type || ja.qIndex != jb.qIndex || ja.axis != jb.axis ||
        ja.lower.size() != jb.lower.size() || ja.lower != jb.lower || ja.upper != jb.upper)
      fail(f + "has another joint than in mode 0 (type, axis, qIndex or limits)");
    if (ja.type != kin::JointType::kFixed &&
        (a.parent != b.parent || !samePose(a.origin, b.origin)))
      fail(f + "has a " + kin::jointTypeName(ja.type) +
           " joint and changed its parent or origin (only fixed frames may switch)");
  }
}

}  // namespace

int addManipulationFrame(kin::Model& model, int frame, const Vec3& point, const std::string& name) {
  if (frame < 0 || frame >= model.numFrames())
    throw std::invalid_argument("komo::addManipulationFrame: frame outside the model");
  kin::Frame f;
  f.name = name;
  f.parent = frame;
  f.origin = Pose::translation(point);
  f.joint.type = kin::JointType::kFree;
  return model.addFrame(std::move(f));
}

std::vector<int> coordinatesOf(const kin::Model& model, int frame) {
  const kin::Joint& j = model.frame(frame).joint;
  std::vector<int> out;
  for (int k = 0; k < kin::jointDim(j.type); ++k) out.push_back(j.qIndex + k);
  return out;
}

uint64_t PairRules::key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

void PairRules::exclude(int frameA, int frameB) { excluded_[key(frameA, frameB)] = 1; }

void PairRules::setMargin(int frameA, int frameB, double margin) {
  if (!(std::isfinite(margin) && margin >= 0.0))
    throw std::invalid_argument("komo::PairRules::setMargin: margin must be finite and >= 0");
  margins_[key(frameA, frameB)] = margin;
}

bool PairRules::excluded(int frameA, int frameB) const {
  return !excluded_.empty() && excluded_.count(key(frameA, frameB)) > 0;
}

double PairRules::margin(int frameA, int frameB, double fallback) const {
  if (margins_.empty()) return fallback;
  const auto it = margins_.find(key(frameA, frameB));
  return it == margins_.end() ? fallback : it->second;
}

Path::Path(std::shared_ptr<const kin::Model> model, int slices, double dt, VecX initial)
    : T_(slices), dt_(dt), initial_(std::move(initial)) {
  if (!model) fail("null model");
  if (slices < 1) fail("needs at least one slice, got " + std::to_string(slices));
  if (!(std::isfinite(dt) && dt > 0)) fail("dt must be finite and > 0");
  if (initial_.size() != model->nq())
    fail("initial configuration has " + std::to_string(initial_.size()) + " entries, nq is " +
         std::to_string(model->nq()));
  if (!initial_.allFinite()) fail("initial configuration is not finite");
  models_.push_back(std::move(model));
  begin_.push_back(0);
  rules_.emplace_back();
}

int Path::addMode(int first, std::shared_ptr<const kin::Model> model) {
  if (!model) fail("null model");
  if (first <= begin_.back() || first >= T_)
    fail("mode must start after slice " + std::to_string(begin_.back()) + " and before " +
         std::to_string(T_) + ", got " + std::to_string(first));
  checkSameLayout(*models_.front(), *model, numModes());
  models_.push_back(std::move(model));
  begin_.push_back(first);
  rules_.emplace_back();
  return numModes() - 1;
}

int Path::modeOf(int t) const {
  if (t <= 0) return 0;
  const auto it = std::upper_bound(begin_.begin(), begin_.end(), t);
  return static_cast<int>(it - begin_.begin()) - 1;
}

void Path::setCollisionModel(std::shared_ptr<const collision::Model> model) {
  if (!model) fail("null collision model");
  const kin::Model& m0 = *models_.front();
  if (model->numShapes() != m0.numShapes()) fail("collision model has other shapes than mode 0");
  for (int s = 0; s < model->numShapes(); ++s) {
    const collision::ShapeId id = model->shapeId(s);
    if (id.frame >= m0.numFrames() ||
        id.shape >= static_cast<int>(m0.frame(id.frame).shapes.size()))
      fail("collision model has other shapes than mode 0");
  }
  collision_ = std::move(model);
}

void Path::addTerm(FeaturePtr feature, optim::TermType type, double scale, int first, int last,
                   VecX target) {
  if (!feature) fail("null feature");
  if (!(std::isfinite(scale) && scale != 0.0)) fail("term scale must be finite and non-zero");
  if (!target.allFinite()) fail("term '" + feature->name() + "': target must be finite");
  if (first < 0 || last < first || last >= T_)
    fail("term '" + feature->name() + "' on slices " + std::to_string(first) + ".." +
         std::to_string(last) + " outside 0.." + std::to_string(T_ - 1));
  const int order = feature->order();
  if (order < 0 || order > 2)
    fail("feature '" + feature->name() + "' has order " + std::to_string(order) +
         " (k = 2: 0, 1 or 2)");
  if (feature->usesCollision() && !collision_) {
    auto cm = std::make_shared<collision::Model>(*models_.front());
    cm->excludeAdjacentFrames();
    collision_ = std::move(cm);
  }
  terms_.push_back(Term{std::move(feature), type, scale, first, last, std::move(target)});
}

Path switchedPath(std::shared_ptr<const kin::Model> base, int slices, double dt, VecX initial,
                  std::vector<Switch> switches) {
  std::stable_sort(switches.begin(), switches.end(),
                   [](const Switch& a, const Switch& b) { return a.slice < b.slice; });
  for (const Switch& s : switches)
    if (s.slice < 0 || s.slice >= slices)
      fail("switch of frame " + std::to_string(s.frame) + " at slice " + std::to_string(s.slice) +
           " outside 0.." + std::to_string(slices - 1));
  std::shared_ptr<const kin::Model> model = std::move(base);
  auto apply = [&](size_t& i) {
    kin::Model next = *model;
    const int slice = switches[i].slice;
    for (; i < switches.size() && switches[i].slice == slice; ++i)
      next = kin::reattach(next, switches[i].frame, switches[i].parent, switches[i].relative);
    model = std::make_shared<const kin::Model>(std::move(next));
  };
  size_t i = 0;
  if (!switches.empty() && switches.front().slice == 0) apply(i);
  Path path(model, slices, dt, std::move(initial));
  while (i < switches.size()) {
    const int slice = switches[i].slice;
    apply(i);
    path.addMode(slice, model);
  }
  return path;
}

}  // namespace lgp::komo
