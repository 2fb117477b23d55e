#include "lgp/ui/scene_draw.hpp"

#include <algorithm>
#include <cmath>

namespace lgp::ui {

Eigen::Vector4f kindColour(const std::string& kind) {
  // Distinct hues per kind that stay apart under the renderer's lighting; the table is muted so
  // the pieces stand out against it.
  if (kind == "table") return {0.55f, 0.47f, 0.40f, 1.f};
  if (kind == "block") return {0.90f, 0.55f, 0.20f, 1.f};
  if (kind == "cylinder") return {0.25f, 0.55f, 0.90f, 1.f};
  if (kind == "board") return {0.40f, 0.75f, 0.35f, 1.f};
  if (kind == "cup") return {0.90f, 0.25f, 0.35f, 1.f};
  return {0.7f, 0.7f, 0.7f, 1.f};
}

Eigen::Vector4f robotColour(int link) {
  // Brushed-steel greys with a slight blue cast: no body kind is grey-blue, and both shades stay
  // darker than the neutral grey of an unknown kind.
  return link % 2 == 0 ? Eigen::Vector4f(0.42f, 0.45f, 0.50f, 1.f)
                       : Eigen::Vector4f(0.30f, 0.32f, 0.36f, 1.f);
}

int robotItemId(const planner::SceneModel& model, int shape) { return 2 * model.size() + shape; }

int robotShapeOfItem(const planner::SceneModel& model, int id) {
  const int shape = id - 2 * model.size();
  return shape >= 0 && shape < static_cast<int>(model.robot.shapes.size()) ? shape : -1;
}

Eigen::Vector4f contactColour(double distance, double margin) {
  if (distance < margin) return {0.95f, 0.15f, 0.12f, 1.f};
  if (distance < margin + 0.01) return {1.0f, 0.55f, 0.05f, 1.f};
  return {0.25f, 0.85f, 0.30f, 1.f};
}

namespace {

// Trail widths (pixels) and how much of the colour the untravelled rest keeps.
constexpr float kTrailWidth = 2.5f, kTrailRestWidth = 1.5f, kTrailRestAlpha = 0.35f;
const Eigen::Vector4f kHandTrail(1.0f, 0.85f, 0.25f, 1.f);

// A trail's points closer than this to the previous one are left out, metres: a body rests for
// most of a plan (hundreds of equal points) and the hand creeps near its keyframes.
constexpr double kTrailStep = 0.005;        // a path shorter than this is no trail, metres
constexpr double kTrailTolerance = 0.0015;  // the simplified trail's distance to the path, m

// The whole path faint, the travelled part up to `frame` bright and on to `now`. `path` has a
// point per frame, simplified to within kTrailTolerance (a fraction of the line's width at a
// workbench's viewing distance).
void addTrail(render::DrawList& list, const std::vector<Vec3>& path, const Vec3& now, int frame,
              const Eigen::Vector4f& colour) {
  if (path.size() < 2) return;
  render::LineSet rest, done;
  rest.colour = Eigen::Vector4f(colour.x(), colour.y(), colour.z(), kTrailRestAlpha);
  rest.width = kTrailRestWidth;
  done.colour = colour;
  done.width = kTrailWidth;
  const int upTo = std::clamp(frame, 0, static_cast<int>(path.size()) - 1);
  double extent = 0;
  for (const Vec3& p : path) extent = std::max(extent, (p - path.front()).norm());
  if (extent < kTrailStep) return;  // it does not move
  for (int i : simplifyPolyline(path, kTrailTolerance)) {
    rest.points.push_back(path[i].cast<float>());
    if (i <= upTo) done.points.push_back(path[i].cast<float>());
  }
  done.points.push_back(now.cast<float>());
  list.lines.push_back(std::move(rest));
  list.lines.push_back(std::move(done));
}

render::DrawItem itemOf(const planner::BodyModel& b, const Pose& pose, const MeshLookup& meshes) {
  render::DrawItem it;
  const int mesh = (!b.mesh.empty() && meshes) ? meshes(b.mesh) : -1;
  if (mesh >= 0) {
    it.primitive = render::Primitive::kMesh;
    it.mesh = mesh;
    it.size = Eigen::Vector3f::Ones();
  } else if (b.shape == geom::ShapeType::kCylinder) {
    it.primitive = render::Primitive::kCylinder;
    it.size = Eigen::Vector3f(static_cast<float>(b.size.x()), static_cast<float>(b.size.y()), 0);
  } else {
    it.primitive = render::Primitive::kBox;
    it.size = b.size.cast<float>();
  }
  it.position = pose.pos.cast<float>();
  it.rotation = pose.rot.cast<float>();
  it.colour = kindColour(b.kind);
  return it;
}

// Pieces of one kind in slightly different shades (lightness x0.84..1.16, spread by the golden
// ratio so bodies next in the scene's order differ most): stacked boards of one colour read as
// separate boards. Tables keep their colour.
Eigen::Vector4f shadeOf(const Eigen::Vector4f& c, const planner::BodyModel& b, int index) {
  if (b.kind == "table") return c;
  const double f = std::fmod(0.5 + index * 0.6180339887498949, 1.0);
  const float k = static_cast<float>(0.84 + 0.32 * f);
  return {std::min(1.f, c.x() * k), std::min(1.f, c.y() * k), std::min(1.f, c.z() * k), c.w()};
}

bool samePose(const Pose& a, const Pose& b, double tol) {
  return (a.pos - b.pos).norm() <= tol && a.rot.angularDistance(b.rot) <= tol;
}

render::DrawItem robotItemOf(const planner::RobotShape& s, const Pose& pose,
                             const MeshLookup& meshes) {
  render::DrawItem it;
  const int mesh = (!s.mesh.empty() && meshes) ? meshes(s.mesh) : -1;
  switch (s.shape) {
    case geom::ShapeType::kCylinder:
      it.primitive = render::Primitive::kCylinder;
      it.size = Eigen::Vector3f(static_cast<float>(s.size.x()), static_cast<float>(s.size.y()), 0);
      break;
    case geom::ShapeType::kSphere:
      it.primitive = render::Primitive::kSphere;
      it.size = Eigen::Vector3f(static_cast<float>(s.size.x()), 0, 0);
      break;
    case geom::ShapeType::kCapsule:
      it.primitive = render::Primitive::kCapsule;
      it.size = Eigen::Vector3f(static_cast<float>(s.size.x()), static_cast<float>(s.size.y()), 0);
      break;
    case geom::ShapeType::kMesh:
      // A mesh that cannot be drawn shows as a small box at its centre rather than nothing.
      it.primitive = mesh >= 0 ? render::Primitive::kMesh : render::Primitive::kBox;
      it.mesh = mesh;
      it.size = mesh >= 0 ? Eigen::Vector3f(s.scale.cast<float>())
                          : Eigen::Vector3f(Eigen::Vector3f::Constant(0.03f));
      break;
    case geom::ShapeType::kBox:
      it.primitive = render::Primitive::kBox;
      it.size = s.size.cast<float>();
      break;
  }
  it.position = pose.pos.cast<float>();
  it.rotation = pose.rot.cast<float>();
  // A URDF material's colour where the description gives one, else the robot's shade per link.
  it.colour = s.rgba.isZero() ? robotColour(s.link) : s.rgba.cast<float>();
  return it;
}

}  // namespace

render::DrawList sceneDrawList(const planner::SceneModel& model, const std::vector<Pose>& poses,
                               const SceneDrawOptions& options, const MeshLookup& meshes) {
  render::DrawList list;
  const std::vector<planner::BodyModel>& bodies = model.bodies;
  const size_t n = std::min(bodies.size(), poses.size());
  const std::vector<planner::RobotShape>& shapes = model.robot.shapes;
  const bool robot = options.robot && options.robot->size() == shapes.size();
  list.items.reserve(n * (options.ghost ? 2 : 1) + (robot ? shapes.size() : 0));
  for (size_t i = 0; i < n; ++i) {
    render::DrawItem it = itemOf(bodies[i], poses[i], meshes);
    it.colour = shadeOf(it.colour, bodies[i], static_cast<int>(i));
    it.id = static_cast<int>(i);
    if (static_cast<int>(i) == options.selectedBody) it.style = render::Style::kSelected;
    if (std::find(options.highlight.begin(), options.highlight.end(), static_cast<int>(i)) !=
        options.highlight.end())
      it.style = render::Style::kFlagged;
    list.items.push_back(it);
  }
  if (options.ghost) {
    const std::vector<Pose>& g = *options.ghost;
    for (size_t i = 0; i < std::min(g.size(), bodies.size()); ++i) {
      if (i < n && samePose(poses[i], g[i], options.ghostTolerance)) continue;
      render::DrawItem it = itemOf(bodies[i], g[i], meshes);
      it.colour = shadeOf(it.colour, bodies[i], static_cast<int>(i));
      it.id = static_cast<int>(bodies.size() + i);
      it.style = render::Style::kGhost;
      list.items.push_back(it);
    }
  }
  if (robot) {
    for (size_t k = 0; k < shapes.size(); ++k) {
      render::DrawItem it = robotItemOf(shapes[k], (*options.robot)[k], meshes);
      it.id = robotItemId(model, static_cast<int>(k));
      if (std::find(options.highlightLinks.begin(), options.highlightLinks.end(), shapes[k].link) !=
          options.highlightLinks.end())
        it.style = render::Style::kFlagged;
      list.items.push_back(it);
    }
  }
  if (options.ghostRobot && options.ghostRobot->size() == shapes.size()) {
    for (size_t k = 0; k < shapes.size(); ++k) {
      render::DrawItem it = robotItemOf(shapes[k], (*options.ghostRobot)[k], meshes);
      it.id = -1;  // not picked: the ghost's robot is only there to compare motions
      it.style = render::Style::kGhost;
      list.items.push_back(it);
    }
  }
  return list;
}

// The points of `path` a polyline needs to stay within `tolerance` of it (Douglas-Peucker,
// iterative): a smooth path of a thousand slices keeps a few dozen, the first and the last
// always.
std::vector<int> simplifyPolyline(const std::vector<Vec3>& path, double tolerance) {
  const int n = static_cast<int>(path.size());
  if (n == 0) return {};
  std::vector<char> keep(n, 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<int, int>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    if (b - a < 2) continue;
    const Vec3 d = path[b] - path[a];
    const double len2 = d.squaredNorm();
    int far = -1;
    double farDist = tolerance;
    for (int i = a + 1; i < b; ++i) {
      const Vec3 v = path[i] - path[a];
      const double t = len2 > 0 ? std::clamp(v.dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (v - t * d).norm();
      if (dist > farDist) farDist = dist, far = i;
    }
    if (far < 0) continue;
    keep[far] = 1;
    spans.push_back({a, far});
    spans.push_back({far, b});
  }
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (keep[i]) out.push_back(i);
  return out;
}

void addTrails(render::DrawList& list, const planner::SceneModel& model, const Clip& clip,
               const ClipSample& sample) {
  if (clip.empty()) return;
  std::vector<Vec3> path;
  path.reserve(clip.numFrames());
  if (static_cast<int>(clip.hand.size()) == clip.numFrames()) {
    for (const Pose& p : clip.hand) path.push_back(p.pos);
    addTrail(list, path, sample.hand.pos, sample.frame, kHandTrail);
  }
  for (int b : clip.movedBodies) {
    if (b < 0 || b >= model.size() || b >= static_cast<int>(sample.bodies.size())) continue;
    path.clear();
    for (const std::vector<Pose>& frame : clip.bodies)
      if (b < static_cast<int>(frame.size())) path.push_back(frame[b].pos);
    if (static_cast<int>(path.size()) != clip.numFrames()) continue;
    // The body's colour lightened, so its trail reads against the body itself.
    const Eigen::Vector4f c = kindColour(model.bodies[b].kind);
    const Eigen::Vector4f light(0.5f + 0.5f * c.x(), 0.5f + 0.5f * c.y(), 0.5f + 0.5f * c.z(), 1.f);
    addTrail(list, path, sample.bodies[b].pos, sample.frame, light);
  }
}

void addContactMarkers(render::DrawList& list, const std::vector<ClosestPair>& pairs) {
  constexpr float kCross = 0.008f;  // half length of the cross arms, metres
  for (const ClosestPair& p : pairs) {
    render::LineSet l;
    l.strip = false;
    l.onTop = true;
    l.width = 3.f;
    l.colour = contactColour(p.distance, p.margin);
    const Eigen::Vector3f a = p.pointA.cast<float>(), b = p.pointB.cast<float>();
    l.points = {a, b};
    for (const Eigen::Vector3f& c : {a, b})
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3f d = kCross * Eigen::Vector3f::Unit(axis);
        l.points.push_back(c - d);
        l.points.push_back(c + d);
      }
    list.lines.push_back(std::move(l));
  }
}

}  // namespace lgp::ui
