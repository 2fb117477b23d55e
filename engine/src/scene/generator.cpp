// Random tower problems (the paper's experiment): kinds, sizes, shelf packing on a large table.
#include "lgp/scene/generator.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <numeric>

#include "lgp/core/rng.hpp"

namespace lgp::scene {
namespace {

constexpr double kTableTop = 0.6;         // world z of both table tops, metres
constexpr double kTableThickness = 0.05;  // table slabs
constexpr double kGap = 0.04;             // footprint cell clearance before jitter
constexpr double kJitter = 0.015;         // < kGap / 2: neighbours keep >= 1 cm apart
constexpr double kMargin = 0.05;          // from the outermost cells to the table edge
constexpr double kSiteSize = 0.6;         // the build site's top, square
constexpr double kSiteDistance = 0.4;     // between the tables' edges
// The carriage flies this high above the table tops; its trans3 limits are relative to it.
constexpr double kCarriageHeight = 1.0;

// Rounded by division, so that the result is the double nearest to the decimal and the writer
// prints it short ("0.1234", not "0.12340000000000001").
double roundTo(double x, double unitsPerMetre) {
  return std::round(x * unitsPerMetre) / unitsPerMetre;
}
double mm(double x) { return roundTo(x, 1e3); }
double cm(double x) { return roundTo(x, 1e2); }
double tenthMm(double x) { return roundTo(x, 1e4); }

struct Row {
  size_t first, last;  // cells [first, last)
  double y0, depth;    // metres
};

struct Packing {
  std::vector<Row> rows;
  std::vector<double> cellX;  // left edge of each cell in its row
  double width = 0, depth = 0;
};

// Next-fit shelf packing of cells (x, y extents) in the given order into rows of `rowWidth`.
Packing pack(const std::vector<Vec2>& cells, double rowWidth) {
  Packing p;
  p.cellX.resize(cells.size());
  double x = 0;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (p.rows.empty() || x + cells[i].x() > rowWidth) {
      const double y0 = p.rows.empty() ? 0 : p.rows.back().y0 + p.rows.back().depth;
      p.rows.push_back({i, i, y0, 0});
      x = 0;
    }
    p.cellX[i] = x;
    x += cells[i].x();
    p.width = std::max(p.width, x);
    p.rows.back().last = i + 1;
    p.rows.back().depth = std::max(p.rows.back().depth, cells[i].y());
  }
  p.depth = p.rows.back().y0 + p.rows.back().depth;
  return p;
}

}  // namespace

bool GeneratorOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  if (objects < 1 || objects > 1000) return bad("the number of objects must be in 1..1000");
  if (!(cylinderFraction >= 0 && cylinderFraction <= 1))
    return bad("the cylinder fraction must be in [0, 1]");
  if (!(blockFraction >= 0 && blockFraction <= 1))
    return bad("the block fraction must be in [0, 1]");
  if (cylinderFraction + blockFraction > 1 + 1e-12)
    return bad("the cylinder and block fractions must sum to at most 1 (the rest are boards)");
  if (!(reach >= 0 && reach <= 10)) return bad("the reach must be in [0, 10] metres");
  if (domain.empty()) return bad("the domain file must be given");
  return true;
}

Scene generateTowerProblem(const GeneratorOptions& opt) {
  assert(opt.IsValid(nullptr));
  Rng rng(opt.seed);

  // Kinds: exact shares of the non-cup objects, shuffled so that the kinds mix on the table.
  const int building = opt.objects - (opt.cup ? 1 : 0);
  const int cylinders = static_cast<int>(std::lround(building * opt.cylinderFraction));
  const int blocks =
      std::min(building - cylinders, static_cast<int>(std::lround(building * opt.blockFraction)));
  std::vector<ObjectKind> kinds;
  kinds.insert(kinds.end(), cylinders, ObjectKind::kCylinder);
  kinds.insert(kinds.end(), blocks, ObjectKind::kBlock);
  kinds.insert(kinds.end(), building - cylinders - blocks, ObjectKind::kBoard);
  if (opt.cup) kinds.push_back(ObjectKind::kCup);
  rng.shuffle(kinds);

  Scene s;
  s.name = opt.name.empty()
               ? "random" + std::to_string(opt.objects) + "_seed" + std::to_string(opt.seed)
               : opt.name;
  s.domain = opt.domain;
  s.planner.seed = opt.seed;
  if (opt.cup) {
    s.objective.type = ObjectiveType::kCupHeight;
    s.objective.cup = "cup";
  }

  int counter[4] = {0, 0, 0, 0};
  const char* prefix[4] = {"block", "cyl", "board", "cup"};
  for (ObjectKind k : kinds) {
    Object o;
    o.kind = k;
    const int ki = static_cast<int>(k);
    o.name = k == ObjectKind::kCup ? "cup" : prefix[ki] + std::to_string(++counter[ki]);
    switch (k) {
      case ObjectKind::kCylinder:
        o.size = Vec3(0.05, 0.2, 0);
        break;
      case ObjectKind::kBoard:
        o.size = Vec3(mm(rng.uniform(0.1, 0.4)), mm(rng.uniform(0.1, 0.7)), 0.02);
        break;
      case ObjectKind::kBlock:
        o.size =
            Vec3(mm(rng.uniform(0.05, 0.1)), mm(rng.uniform(0.05, 0.1)), mm(rng.uniform(0.1, 0.2)));
        break;
      case ObjectKind::kCup:
        o.size = Vec3(0.04, 0.1, 0);
        o.mesh = opt.cupMesh;
        break;
    }
    s.objects.push_back(o);
  }

  // Shelf packing, next-fit decreasing depth: cells (footprint + gap) sorted by depth fill rows
  // along x, each row as deep as its first cell; of a few row widths the one giving the most
  // nearly square table wins. The object list keeps its shuffled order.
  const size_t n = s.objects.size();
  std::vector<Vec2> footprint(n);
  for (size_t i = 0; i < n; ++i) {
    const Object& o = s.objects[i];
    footprint[i] = o.isRound() ? Vec2::Constant(2 * o.radius()) : Vec2(o.size.head<2>());
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return footprint[a].y() > footprint[b].y(); });
  std::vector<Vec2> cells;
  double area = 0, widest = 0;
  for (size_t i : order) {
    cells.push_back(footprint[i] + Vec2::Constant(kGap));
    area += cells.back().prod();
    widest = std::max(widest, cells.back().x());
  }
  Packing packing = pack(cells, widest);
  for (double factor = 0.8; factor <= 2.0; factor += 0.05) {
    Packing p = pack(cells, std::max(widest, factor * std::sqrt(area)));
    if (std::max(p.width, p.depth) < std::max(packing.width, packing.depth)) packing = p;
  }

  Table big;
  big.name = "table";
  big.size = Vec3(cm(packing.width + 2 * kMargin + 0.005), cm(packing.depth + 2 * kMargin + 0.005),
                  kTableThickness);
  big.pose.pos = Vec3(0, 0, kTableTop - kTableThickness / 2);
  // Jitter inside each cell, both ways by at most kJitter beyond the cell's clearance.
  for (const Row& r : packing.rows)
    for (size_t c = r.first; c < r.last; ++c) {
      Object& o = s.objects[order[c]];
      const Vec2& cell = cells[c];
      const double px = packing.cellX[c] + cell.x() / 2 + rng.uniform(-kJitter, kJitter);
      const double py =
          rng.uniform(r.y0 + cell.y() / 2 - kJitter, r.y0 + r.depth - cell.y() / 2 + kJitter);
      o.pose.pos = Vec3(tenthMm(px - packing.width / 2), tenthMm(py - packing.depth / 2),
                        tenthMm(kTableTop + o.height() / 2));
      o.on = big.name;
    }

  Table site;
  site.name = "build_table";
  site.buildSite = true;
  site.size = Vec3(kSiteSize, kSiteSize, kTableThickness);
  const double siteX = cm(big.size.x() / 2 + kSiteDistance + kSiteSize / 2);
  site.pose.pos = Vec3(siteX, 0, kTableTop - kTableThickness / 2);
  s.tables = {big, site};

  // The carriage flies 1 m above the table tops, reaches over both tables and rises by the
  // options' reach (whatever the pieces allow: a tall enough problem trades height against
  // reach). It starts over
  // the middle of the gap between the tables: the arm hanging down reaches 0.78 m, below the
  // top of a 0.2 m piece on the table (0.8 m), so over the table it could start inside one;
  // over the gap it is clear of every piece and both tables (validateScene checks the start
  // posture).
  const double baseX = cm(big.size.x() / 2 + kSiteDistance / 2);
  const Vec3 base(baseX, 0, kTableTop + kCarriageHeight);
  const double reachY = cm(std::max(big.size.y(), kSiteSize) / 2 + 0.2);
  const double reachZ = cm(opt.reach);
  // The limits are relative to the start: the reach in the world spans both tables.
  s.robot = paperRobot(base, Vec3(cm(-big.size.x() / 2 - 0.2 - baseX), -reachY, -0.8),
                       Vec3(cm(siteX + kSiteSize / 2 + 0.2 - baseX), reachY, reachZ));
  return s;
}

}  // namespace lgp::scene
