#include "lgp/physics/equilibrium.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace lgp::physics {
namespace {

using Polygon = std::vector<Vec2>;

constexpr double kMinArea = 1e-10;        // m^2: a patch below this has no area
constexpr double kSamePoint = 1e-10;      // m: consecutive polygon vertices closer are merged
constexpr double kMeshFaceBand = 0.001;   // m: mesh vertices this close to the bottom or top
constexpr double kTinyArm = 1e-12;        // m: a lever arm this short is rounding, taken as 0
constexpr double kSlackTolerance = 1e-9;  // see Balance::feasible
const double kUprightCos = std::cos(1.0 * M_PI / 180.0);  // z axis within 1 degree

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

// Signed area, positive for counter-clockwise.
double signedArea(const Polygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Drops repeated vertices (also the last against the first); empty when no area is left.
Polygon cleaned(const Polygon& p) {
  Polygon out;
  for (const Vec2& v : p)
    if (out.empty() || (v - out.back()).norm() > kSamePoint) out.push_back(v);
  while (out.size() > 1 && (out.back() - out.front()).norm() <= kSamePoint) out.pop_back();
  if (out.size() < 3 || std::abs(signedArea(out)) < kMinArea) return {};
  return out;
}

// Andrew's monotone chain: the counter-clockwise convex hull of points.
Polygon convexHull(Polygon pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return {};
  Polygon h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return cleaned(h);
}

// Sutherland-Hodgman step: the part of p where n . x >= c.
Polygon clipHalfPlane(const Polygon& p, const Vec2& n, double c) {
  Polygon out;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& a = p[i];
    const Vec2& b = p[(i + 1) % p.size()];
    const double ga = n.dot(a) - c, gb = n.dot(b) - c;
    if (ga >= 0) out.push_back(a);
    if ((ga >= 0) != (gb >= 0)) out.push_back(a + (ga / (ga - gb)) * (b - a));
  }
  return out;
}

// The unit inward normal of edge a -> b of a counter-clockwise polygon; zero for a point.
Vec2 inwardNormal(const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len = e.norm();
  if (!(len > 0)) return Vec2::Zero();
  return Vec2(-e.y(), e.x()) / len;
}

// The intersection of two convex counter-clockwise polygons.
Polygon intersect(const Polygon& subject, const Polygon& clip) {
  Polygon p = subject;
  for (size_t i = 0; i < clip.size() && !p.empty(); ++i) {
    const Vec2 n = inwardNormal(clip[i], clip[(i + 1) % clip.size()]);
    if (n.isZero()) continue;
    p = clipHalfPlane(p, n, n.dot(clip[i]));
  }
  return cleaned(p);
}

// A convex counter-clockwise polygon with every edge moved inward by d: the intersection of the
// shifted half-planes, each of which lies inside the polygon's own.
Polygon eroded(const Polygon& poly, double d) {
  if (d <= 0) return poly;
  Polygon p = poly;
  for (size_t i = 0; i < poly.size() && !p.empty(); ++i) {
    const Vec2 n = inwardNormal(poly[i], poly[(i + 1) % poly.size()]);
    if (n.isZero()) continue;
    p = clipHalfPlane(p, n, n.dot(poly[i]) + d);
  }
  return cleaned(p);
}

// Rejects what cannot be measured; empty when the body is fine.
// The flat faces of an upright body in the world: footprints (empty: no flat face) and heights.
struct Faces {
  bool upright = false;
  Polygon bottom, top;
  double bottomZ = 0, topZ = 0;
  Vec2 com = Vec2::Zero();
};

Faces facesOf(const Body& b, const MarginOptions& o) {
  Faces f;
  const Pose pose(b.pose.pos, b.pose.rot.normalized());
  f.upright = (pose.rot * Vec3::UnitZ()).z() >= kUprightCos;
  f.com = pose.pos.head<2>();
  f.bottomZ = pose.pos.z() - b.shape.bottomDepth();
  f.topZ = pose.pos.z() + b.shape.topHeight();
  if (!f.upright) return f;
  auto world = [&](const Polygon& local, double z) {
    Polygon out;
    for (const Vec2& v : local) out.push_back((pose * Vec3(v.x(), v.y(), z)).head<2>());
    return out;
  };
  const Vec3& s = b.shape.size;
  switch (b.shape.type) {
    case geom::ShapeType::kBox: {
      const double hx = 0.5 * s.x(), hy = 0.5 * s.y();
      const Polygon r = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      f.bottom = cleaned(world(r, -0.5 * s.z()));
      f.top = cleaned(world(r, 0.5 * s.z()));
      break;
    }
    case geom::ShapeType::kCylinder: {
      Polygon r;
      for (int k = 0; k < o.circleSides; ++k) {
        const double a = 2 * M_PI * k / o.circleSides;
        r.emplace_back(s.x() * std::cos(a), s.x() * std::sin(a));
      }
      f.bottom = cleaned(world(r, -0.5 * s.y()));
      f.top = cleaned(world(r, 0.5 * s.y()));
      break;
    }
    case geom::ShapeType::kMesh: {
      const double lo = b.shape.mesh->lower().z(), hi = b.shape.mesh->upper().z();
      Polygon bottom, top;
      for (const Vec3& v : b.shape.mesh->vertices) {
        const Vec2 xy = (pose * v).head<2>();
        if (v.z() <= lo + kMeshFaceBand) bottom.push_back(xy);
        if (v.z() >= hi - kMeshFaceBand) top.push_back(xy);
      }
      f.bottom = convexHull(bottom);
      f.top = convexHull(top);
      break;
    }
    case geom::ShapeType::kSphere:
    case geom::ShapeType::kCapsule:
      break;
  }
  // A proper rotation keeps the counter-clockwise order; a mirrored input would not.
  for (Polygon* p : {&f.bottom, &f.top})
    if (signedArea(*p) < 0) std::reverse(p->begin(), p->end());
  return f;
}

struct GlpDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};

// The balance equations of a set of free bodies for the patches shrunk by one d.
class Balance {
 public:
  Balance(const std::vector<Body>& bodies, const std::vector<Faces>& faces,
          const std::vector<Contact>& contacts)
      : bodies_(bodies), faces_(faces), contacts_(contacts) {
    for (const Body& b : bodies) maxMass_ = std::max(maxMass_, b.mass);
  }

  // Whether compressive forces on the patches shrunk by d balance every body with
  // checked[i] (the others are fixed supports).
  bool feasible(double d, const std::vector<bool>& checked) const {
    const int n = static_cast<int>(bodies_.size());
    std::vector<int> row(n, -1);  // first of the body's three rows (0-based), -1: not checked
    int rows = 0;
    for (int i = 0; i < n; ++i)
      if (checked[i]) row[i] = 3 * rows++;
    if (rows == 0) return true;

    // One column per vertex of every shrunk patch touching a checked body; entries (row, value)
    // with forces in units of the heaviest weight and moments in units of the longest lever
    // arm of their row. So every entry is in [-1, 1] and GLPK's own scaling is not needed.
    struct Entry {
      int row, col;
      double value;
    };
    std::vector<Entry> entries;
    std::vector<bool> loaded(n, false);  // a checked body with a patch below it
    int cols = 0;
    for (const Contact& c : contacts_) {
      if (row[c.lower] < 0 && row[c.upper] < 0) continue;
      const Polygon patch = eroded(c.patch, d);
      if (patch.empty()) continue;
      if (row[c.upper] >= 0) loaded[c.upper] = true;
      for (const Vec2& p : patch) {
        for (auto [body, sign] : {std::pair{c.upper, 1.0}, {c.lower, -1.0}}) {
          if (row[body] < 0) continue;
          Vec2 r = p - faces_[body].com;
          // A vertex on an axis through the centre gets an arm of rounding noise (1e-17 m):
          // zero, so that no entry is many orders of magnitude below the rest of its row.
          r = r.unaryExpr([](double x) { return std::abs(x) < kTinyArm ? 0.0 : x; });
          entries.push_back({row[body], cols, sign});
          entries.push_back({row[body] + 1, cols, sign * r.y()});
          entries.push_back({row[body] + 2, cols, -sign * r.x()});
        }
        ++cols;
      }
    }
    for (int i = 0; i < n; ++i)
      if (row[i] >= 0 && !loaded[i]) return false;  // its weight has nothing to stand on

    std::vector<double> lever(3 * rows, 0.0);
    for (const Entry& e : entries) lever[e.row] = std::max(lever[e.row], std::abs(e.value));
    std::vector<int> ia = {0}, ja = {0};
    std::vector<double> ar = {0};
    for (const Entry& e : entries) {
      if (e.value == 0) continue;
      const double value = e.row % 3 == 0 ? e.value : e.value / lever[e.row];
      ia.push_back(e.row + 1);
      ja.push_back(e.col + 1);
      ar.push_back(value);
    }

    // Phase one by hand: every row gets a slack of either sign, and the simplex minimizes
    // their sum. That LP is always feasible and bounded, so the floating-point simplex never
    // has to prove infeasibility: it judged these degenerate systems (a centred column of
    // 32-gon patches: hundreds of forces for a few equations) "infeasible" where they are not.
    // The exact rational simplex that checked its "no" before had not finished after 6 minutes
    // on an 81-level tower (the rationals grow down the chain). Balance holds when the slacks sum
    // below kSlackTolerance, in the units of the rows (weights of the heaviest body, moments of the
    // longest arm): a patch 0.1 mm (the bisection's resolution) too small leaves about 1e-4 per
    // row.
    const int forces = cols;
    for (int r = 0; r < 3 * rows; ++r) {
      for (double sign : {1.0, -1.0}) {
        ia.push_back(r + 1);
        ja.push_back(++cols);
        ar.push_back(sign);
      }
    }
    std::unique_ptr<glp_prob, GlpDeleter> lp(glp_create_prob());
    glp_set_obj_dir(lp.get(), GLP_MIN);
    glp_add_rows(lp.get(), 3 * rows);
    for (int i = 0; i < n; ++i) {
      if (row[i] < 0) continue;
      const double weight = bodies_[i].mass / maxMass_;
      glp_set_row_bnds(lp.get(), row[i] + 1, GLP_FX, weight, weight);
      glp_set_row_bnds(lp.get(), row[i] + 2, GLP_FX, 0, 0);
      glp_set_row_bnds(lp.get(), row[i] + 3, GLP_FX, 0, 0);
    }
    glp_add_cols(lp.get(), cols);
    for (int j = 1; j <= cols; ++j) {
      glp_set_col_bnds(lp.get(), j, GLP_LO, 0, 0);
      glp_set_obj_coef(lp.get(), j, j > forces ? 1.0 : 0.0);
    }
    glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());

    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    if (glp_simplex(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) {
      glp_std_basis(lp.get());  // a singular basis on the way: once more from the slack basis
      if (glp_simplex(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return false;
    }
    return glp_get_obj_val(lp.get()) <= kSlackTolerance;
  }

 private:
  const std::vector<Body>& bodies_;
  const std::vector<Faces>& faces_;
  const std::vector<Contact>& contacts_;
  double maxMass_ = 0;
};

// See MarginResult::limiting: the first body of the top-down order at which balance fails.
int limitingBody(const std::vector<Body>& bodies, const std::vector<Faces>& faces,
                 const Balance& balance, double d) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
    if (!bodies[i].isStatic()) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return faces[a].bottomZ > faces[b].bottomZ; });
  // Checking more bodies only adds equations: bisect on the length of the checked prefix.
  auto prefixFeasible = [&](size_t k) {
    std::vector<bool> checked(bodies.size(), false);
    for (size_t i = 0; i < k; ++i) checked[order[i]] = true;
    return balance.feasible(d, checked);
  };
  size_t lo = 0, hi = order.size();  // lo feasible (nothing checked), hi infeasible
  while (hi - lo > 1) {
    const size_t mid = (lo + hi) / 2;
    (prefixFeasible(mid) ? lo : hi) = mid;
  }
  return order.empty() ? -1 : order[hi - 1];
}

// Every pair (lower, upper) where upright `upper` rests on upright `lower` and one of them is
// free, ordered by (upper, lower).
std::vector<Contact> contactsOf(const std::vector<Body>& bodies, const std::vector<Faces>& faces,
                                const MarginOptions& options) {
  std::vector<Contact> contacts;
  const int n = static_cast<int>(bodies.size());
  for (int upper = 0; upper < n; ++upper) {
    for (int lower = 0; lower < n; ++lower) {
      const Faces &a = faces[lower], &b = faces[upper];
      if (lower == upper || !a.upright || !b.upright) continue;
      if (bodies[lower].isStatic() && bodies[upper].isStatic()) continue;
      if (!(std::abs(b.bottomZ - a.topZ) <= options.touchTolerance)) continue;
      if (a.top.empty() || b.bottom.empty()) continue;
      Polygon patch = intersect(b.bottom, a.top);
      if (patch.empty()) continue;
      contacts.push_back({lower, upper, std::move(patch)});
    }
  }
  return contacts;
}

}  // namespace

bool MarginOptions::IsValid(std::string* why) const {
  if (!(touchTolerance >= 0) || !std::isfinite(touchTolerance))
    return fail(why, "touchTolerance must be a finite distance >= 0 m");
  if (!(maxMargin > 0 && maxMargin <= 10)) return fail(why, "maxMargin must be in (0, 10] m");
  if (!(resolution >= 1e-9 && resolution <= maxMargin))
    return fail(why, "resolution must be in [1e-9 m, maxMargin]");
  if (circleSides < 3 || circleSides > 4096) return fail(why, "circleSides must be in 3..4096");
  if (!(gravity > 0) || !std::isfinite(gravity)) return fail(why, "gravity must be > 0");
  return true;
}

MarginResult equilibriumMargin(const std::vector<Body>& bodies, const MarginOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("invalid margin options: " + why);
  MarginResult r;
  if (bodies.empty()) {
    r.message = "no bodies";
    return r;
  }
  why = firstInvalidBody(bodies);
  if (!why.empty()) {
    r.message = "invalid body: " + why;
    return r;
  }

  const int n = static_cast<int>(bodies.size());
  std::vector<Faces> faces;
  for (const Body& b : bodies) faces.push_back(facesOf(b, options));
  r.contacts = contactsOf(bodies, faces, options);
  std::vector<bool> supported(n, false);
  for (const Contact& c : r.contacts) supported[c.upper] = true;
  for (int i = 0; i < n; ++i)
    if (!faces[i].upright || (!bodies[i].isStatic() && !supported[i])) r.unsupported.push_back(i);
  if (!r.unsupported.empty()) return r;

  const Balance balance(bodies, faces, r.contacts);
  std::vector<bool> all(n);
  for (int i = 0; i < n; ++i) all[i] = !bodies[i].isStatic();
  auto name = [&](double d) {
    const int k = limitingBody(bodies, faces, balance, d);
    return k < 0 ? std::string() : bodies[k].name;
  };
  if (!balance.feasible(0, all)) {
    r.limiting = name(0);
    return r;
  }
  r.equilibrium = true;
  if (balance.feasible(options.maxMargin, all)) {
    r.margin = options.maxMargin;
    return r;
  }
  double lo = 0, hi = options.maxMargin;  // lo feasible, hi infeasible
  while (hi - lo > options.resolution) {
    const double mid = 0.5 * (lo + hi);
    (balance.feasible(mid, all) ? lo : hi) = mid;
  }
  r.margin = lo;
  r.limiting = name(hi);
  return r;
}

std::vector<Contact> restingContacts(const std::vector<Body>& bodies,
                                     const MarginOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("invalid margin options: " + why);
  if (!firstInvalidBody(bodies).empty()) return {};
  std::vector<Faces> faces;
  for (const Body& b : bodies) faces.push_back(facesOf(b, options));
  return contactsOf(bodies, faces, options);
}

int stackLevels(const std::vector<Body>& bodies, const MarginOptions& options) {
  const std::vector<Contact> contacts = restingContacts(bodies, options);
  // levels[i]: the free bodies in the longest chain that ends at body i, i included. Bodies
  // are relaxed from the bottom up (ordered by height), so each sees its supporters' values.
  const size_t n = bodies.size();
  std::vector<std::vector<int>> below(n);
  for (const Contact& c : contacts) below[static_cast<size_t>(c.upper)].push_back(c.lower);
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return bodies[static_cast<size_t>(a)].pose.pos.z() <
           bodies[static_cast<size_t>(b)].pose.pos.z();
  });
  std::vector<int> levels(n, 0);
  int deepest = 0;
  for (int i : order) {
    const size_t u = static_cast<size_t>(i);
    if (bodies[u].isStatic()) continue;
    int best = 0;
    for (int l : below[u]) best = std::max(best, levels[static_cast<size_t>(l)]);
    levels[u] = best + 1;
    deepest = std::max(deepest, levels[u]);
  }
  return deepest;
}

}  // namespace lgp::physics
