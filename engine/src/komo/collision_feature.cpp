// Non-collision as rai's accumulated collisions: one row per slice, the sum over the mode's
// counted shape pairs of max(0, margin - d). One row (not one per pair) keeps the pattern fixed
// while pairs come into and leave the margin; its columns are all coordinates of the slice.
#include <cmath>
#include <stdexcept>

#include "lgp/komo/feature.hpp"

namespace lgp::komo {

namespace {

class Collision final : public Feature {
 public:
  explicit Collision(double margin) : margin_(margin) {}
  std::string name() const override { return "collision"; }
  int order() const override { return 0; }
  bool usesCollision() const override { return true; }
  void pattern(const SliceView& v, Pattern& p) const override {
    p.beginRow();
    for (int k = 0; k < v.nq; ++k) p.add(0, k);
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    const collision::Model& cm = *v.collisionModel;
    collision::Data& cd = *v.collisionData;
    const kin::Model& m = v.modelAt(0);
    const kin::Data& d = v.dataAt(0);
    double sum = 0.0;
    if (jac)
      for (int k = 0; k < v.nq; ++k) jac[k] = 0.0;
    collision::DistanceResult r;
    kin::Jacobian& J = v.scratch->jac[0];
    for (const CollisionPair& pair : *v.collisionPairs) {
      const double margin = pair.margin >= 0 ? pair.margin : margin_;
      // Bounding volumes bound the distance from below: nothing to add when even they keep the
      // margin. Spheres first (cheapest), then world AABBs, which are much tighter for the
      // flat boxes of tables and boards.
      const Pose& pa = cd.worldPose(pair.shapeA);
      const Pose& pb = cd.worldPose(pair.shapeB);
      const Vec3 gap = pa.pos - pb.pos;
      if (gap.norm() - pair.radii >= margin) continue;
      const Vec3 reach =
          pa.rotationMatrix().cwiseAbs() * pair.halfA + pb.rotationMatrix().cwiseAbs() * pair.halfB;
      if ((gap.cwiseAbs() - reach).maxCoeff() >= margin) continue;
      const double dist = collision::signedDistance(cm, cd, pair.shapeA, pair.shapeB, &r);
      if (!(dist < margin)) {
        if (std::isnan(dist)) sum = dist;  // reported by the solver as a NaN term
        continue;
      }
      sum += margin - dist;
      if (jac) {
        collision::distanceJacobian(cm, cd, m, d, pair.shapeA, pair.shapeB, r, &J);
        for (size_t c = 0; c < J.cols.size(); ++c) jac[J.cols[c]] -= J.J(0, c);
      }
    }
    phi[0] = sum;
  }

 private:
  double margin_;
};

}  // namespace

FeaturePtr collision(double margin) {
  if (!(std::isfinite(margin) && margin >= 0))
    throw std::invalid_argument("komo::collision: margin must be finite and >= 0 (metres)");
  return std::make_shared<Collision>(margin);
}

}  // namespace lgp::komo
