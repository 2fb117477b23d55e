#pragma once
// Small tower scenes for the level-1 tests: a large table (top at z = 0.6) holding the objects and
// a 0.6 x 0.6 build table "build" (top 0.6), and structures built by hand.
#include <string>
#include <vector>

#include "lgp/levels/structure.hpp"
#include "lgp/scene/scene.hpp"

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

}  // namespace lgp::levels::fixtures
