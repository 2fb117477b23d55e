#include "lgp/levels/objective.hpp"

#include <algorithm>

namespace lgp::levels {

std::unique_ptr<const Objective> Objective::forScene(const scene::Scene& scene) {
  if (scene.objective.type == scene::ObjectiveType::kCupHeight)
    return std::make_unique<CupHeightObjective>(scene.objective);
  return std::make_unique<TowerObjective>(scene.objective);
}

Reward Objective::construction(const scene::Scene& scene, const Structure& s,
                               const std::vector<Pose>& poses, double* supportSum) const {
  Reward out;
  const std::vector<int> depth = constructionDepths(scene, s);
  const double base = scene.buildSite().topZ();
  *supportSum = 0;
  for (int b = s.numTables; b < s.numBodies(); ++b) {
    if (depth[b] <= 0) continue;
    const scene::Object& o = scene.objects[s.objectIndex(b)];
    const double n = static_cast<double>(s.supporters[b].size());
    *supportSum += params_.supportReward * n * n;
    out.depth = std::max(out.depth, depth[b]);
    out.height = std::max(out.height, poses[b].pos.z() + o.primitiveShape().topHeight() - base);
  }
  return out;
}

Reward TowerObjective::reward(const scene::Scene& scene, const Structure& s,
                              const std::vector<Pose>& poses) const {
  double supportSum = 0;
  Reward out = construction(scene, s, poses, &supportSum);
  out.reward = params().depthReward * out.depth + supportSum;
  return out;
}

Reward CupHeightObjective::reward(const scene::Scene& scene, const Structure& s,
                                  const std::vector<Pose>& poses) const {
  double supportSum = 0;
  Reward out = construction(scene, s, poses, &supportSum);
  const std::vector<int> depth = constructionDepths(scene, s);
  const double base = scene.buildSite().topZ();
  for (int b = s.numTables; b < s.numBodies(); ++b) {
    const scene::Object& o = scene.objects[s.objectIndex(b)];
    if (depth[b] <= 0 || o.kind != scene::ObjectKind::kCup) continue;
    if (!params().cup.empty() && params().cup != o.name) continue;
    const double bottom = poses[b].pos.z() - o.primitiveShape().bottomDepth() - base;
    out.reward = params().heightReward * bottom;
  }
  return out;
}

}  // namespace lgp::levels
