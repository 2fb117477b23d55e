#include "lgp/levels/structure.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace lgp::levels {

std::vector<int> Structure::supported(int body) const {
  std::vector<int> out;
  for (int b = 0; b < numBodies(); ++b)
    for (int s : supporters[b])
      if (s == body) {
        out.push_back(b);
        break;
      }
  return out;
}

std::vector<int> Structure::above(int body) const {
  std::vector<char> seen(numBodies(), 0);
  std::vector<int> out, stack{body};
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    for (int c : supported(b))
      if (!seen[c]) {
        seen[c] = 1;
        out.push_back(c);
        stack.push_back(c);
      }
  }
  std::sort(out.begin(), out.end());
  return out;
}

int bodyIndex(const scene::Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.tables.size(); ++i)
    if (scene.tables[i].name == name) return static_cast<int>(i);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name) return static_cast<int>(scene.tables.size() + i);
  return -1;
}

const std::string& bodyName(const scene::Scene& scene, int body) {
  const int nt = static_cast<int>(scene.tables.size());
  return body < nt ? scene.tables[body].name : scene.objects[body - nt].name;
}

Structure initialStructure(const scene::Scene& scene) {
  Structure s;
  s.numTables = static_cast<int>(scene.tables.size());
  const int n = s.numTables + static_cast<int>(scene.objects.size());
  s.supporters.assign(n, {});
  s.placed.assign(n, 0);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const int on = bodyIndex(scene, scene.objects[i].on);
    if (on < 0)
      throw std::invalid_argument("initialStructure: unknown support " + scene.objects[i].on);
    s.supporters[s.numTables + i].push_back(on);
  }
  return s;
}

std::vector<int> supportOrder(const Structure& s) {
  const int n = s.numBodies();
  std::vector<int> order;
  order.reserve(n);
  std::vector<char> state(n, 0);  // 0 new, 1 on the stack, 2 done
  std::function<void(int)> visit = [&](int b) {
    if (state[b] == 2) return;
    if (state[b] == 1) throw std::invalid_argument("structure: supports form a cycle");
    state[b] = 1;
    for (int p : s.supporters[b]) visit(p);
    state[b] = 2;
    order.push_back(b);
  };
  for (int b = 0; b < n; ++b) visit(b);
  return order;
}

void validateStructure(const scene::Scene& scene, const Structure& s) {
  const int nt = static_cast<int>(scene.tables.size());
  const int n = nt + static_cast<int>(scene.objects.size());
  if (s.numTables != nt || s.numBodies() != n || static_cast<int>(s.placed.size()) != n)
    throw std::invalid_argument("structure: sizes do not match the scene");
  for (int b = 0; b < n; ++b) {
    if (b < nt && (!s.supporters[b].empty() || s.placed[b]))
      throw std::invalid_argument("structure: table '" + bodyName(scene, b) + "' cannot be placed");
    if (b >= nt && s.supporters[b].empty())
      throw std::invalid_argument("structure: object '" + bodyName(scene, b) +
                                  "' rests on nothing");
    for (int p : s.supporters[b])
      if (p < 0 || p >= n || p == b)
        throw std::invalid_argument("structure: bad supporter of '" + bodyName(scene, b) + "'");
  }
  supportOrder(s);  // throws on cycles
}

std::vector<int> constructionDepths(const scene::Scene& scene, const Structure& s) {
  std::vector<int> depth(s.numBodies(), -1);
  const int site = bodyIndex(scene, scene.buildSite().name);
  for (int b : supportOrder(s)) {
    if (b == site) {
      depth[b] = 0;
      continue;
    }
    if (s.supporters[b].empty()) continue;
    int d = -1;
    bool all = true;
    for (int p : s.supporters[b]) {
      if (depth[p] < 0) all = false;
      d = std::max(d, depth[p]);
    }
    if (all) depth[b] = d + 1;
  }
  return depth;
}

}  // namespace lgp::levels
