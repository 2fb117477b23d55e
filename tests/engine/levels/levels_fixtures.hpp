#pragma once
// Small tower scenes for the level-1 tests: a large table (top at z = 0.6) holding the objects and
// a 0.6 x 0.6 build table "build" (top 0.6), and structures built by hand.
#include <string>
#include <vector>

#include "lgp/core/rng.hpp"
#include "lgp/levels/end_space.hpp"
#include "lgp/levels/structure.hpp"
#include "lgp/scene/scene.hpp"
#include "support/finite_difference.hpp"

namespace lgp::levels::fixtures {

inline scene::Object object(const std::string& name, scene::ObjectKind kind, const Vec3& size,
                            const Vec3& pos, const std::string& on) {
  scene::Object o;
  o.name = name;
  o.kind = kind;
  o.size = size;
  o.pose = Pose::translation(pos);
  o.on = on;
  return o;
}

// A large table (top at z = 0.6) holding the objects and a 0.6 x 0.6 build table (top 0.6).
inline scene::Scene towerScene(const std::vector<scene::Object>& objects) {
  scene::Scene s;
  s.name = "test";
  scene::Table big;
  big.name = "table";
  big.size = Vec3(2.0, 1.0, 0.05);
  big.pose = Pose::translation(Vec3(0, 0, 0.575));
  scene::Table site;
  site.name = "build";
  site.size = Vec3(0.6, 0.6, 0.05);
  site.pose = Pose::translation(Vec3(0, 1.2, 0.575));
  site.buildSite = true;
  s.tables = {big, site};
  s.objects = objects;
  return s;
}

inline void place(const scene::Scene& sc, Structure& s, const std::string& obj,
                  std::vector<std::string> on) {
  const int b = bodyIndex(sc, obj);
  s.supporters[b].clear();
  for (const auto& n : on) s.supporters[b].push_back(bodyIndex(sc, n));
  s.placed[b] = 1;
}

// The problem's Jacobian against central differences at `trials` random points (half of them
// spread 4x wider), dense and sparse, the sparse one twice (values written into the kept
// pattern).
inline void expectJacobianMatches(EndSpaceProblem& p, int seed, int trials = 6) {
  Rng rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const VecX x = p.initialGuess(rng) * (trial < trials / 2 ? 1.0 : 4.0);
    VecX phi;
    MatX J;
    p.evaluate(x, phi, &J);
    auto f = [&](const VecX& y) {
      VecX v;
      p.evaluate(y, v, nullptr);
      return v;
    };
    EXPECT_TRUE(lgp::test::jacobianNear(J, lgp::test::numericJacobian(f, x, 1e-7), 1e-4)) << trial;
    VecX phiS;
    optim::SparseJacobian JS;
    p.evaluateSparse(x, phiS, &JS);
    p.evaluateSparse(x, phiS, &JS);
    EXPECT_TRUE(phiS.isApprox(phi)) << trial;
    EXPECT_TRUE(MatX(JS).isApprox(J, 1e-12)) << trial;
  }
}

}  // namespace lgp::levels::fixtures
