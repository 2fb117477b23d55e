#include "lgp/ui/camera_view.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace lgp::ui {
namespace {

constexpr float kDegree = static_cast<float>(M_PI / 180.0);

struct Direction {
  const char* name;
  float azimuth, elevation;  // radians
};
// Azimuth 0 is the eye on +x (render::Camera); "front" looks along +y from -y, slightly from
// above so the supports read; "top" is just short of straight down (the look-at basis
// degenerates at the pole).
constexpr Direction kDirections[] = {
    {"three-quarter", -0.75f, 0.6f},
    {"front", static_cast<float>(-M_PI / 2), 0.3f},
    {"back", static_cast<float>(M_PI / 2), 0.3f},
    {"left", static_cast<float>(M_PI), 0.3f},
    {"right", 0.f, 0.3f},
    {"top", static_cast<float>(-M_PI / 2), 1.5f},
};

bool number(std::string_view text, float* v) {
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, *v, std::chars_format::general);
  return !text.empty() && r.ec == std::errc() && r.ptr == end && std::isfinite(*v);
}

}  // namespace

bool parseCameraView(const std::string& text, CameraView* view, std::string* why) {
  CameraView v;
  if (text.find(',') != std::string::npos) {
    float x[6];
    std::string_view rest(text);
    int n = 0;
    bool last = false;  // the field read was the last one of the text
    while (n < 6 && !last) {
      const std::size_t comma = rest.find(',');
      if (!number(rest.substr(0, comma), &x[n])) {
        *why =
            "AZ,EL,DIST,X,Y,Z expected (six numbers: degrees, degrees, metres), got '" + text + "'";
        return false;
      }
      ++n;
      last = comma == std::string_view::npos;
      if (!last) rest.remove_prefix(comma + 1);
    }
    if (n != 6 || !last) {
      *why = "AZ,EL,DIST,X,Y,Z expected (six numbers), got '" + text + "'";
      return false;
    }
    if (!(x[1] >= -89.f && x[1] <= 89.f)) {
      *why = "the elevation EL must be in -89..89 degrees, got '" + text + "'";
      return false;
    }
    if (!(x[2] > 0.f && x[2] <= 1000.f)) {
      *why = "the distance DIST must be in (0, 1000] metres, got '" + text + "'";
      return false;
    }
    v.frame = CameraView::Frame::kPose;
    v.azimuth = x[0] * kDegree;
    v.elevation = x[1] * kDegree;
    v.distance = x[2];
    v.target = Eigen::Vector3f(x[3], x[4], x[5]);
    *view = v;
    return true;
  }
  const std::size_t colon = text.find(':');
  std::string what = text.substr(0, colon);
  std::string direction = colon == std::string::npos ? "" : text.substr(colon + 1);
  auto findDirection = [](const std::string& name) -> const Direction* {
    for (const Direction& d : kDirections)
      if (name == d.name) return &d;
    return nullptr;
  };
  if (colon == std::string::npos && findDirection(what)) {
    direction = what;
    what = "workspace";
  }
  if (what == "workspace")
    v.frame = CameraView::Frame::kWorkspace;
  else if (what == "tower")
    v.frame = CameraView::Frame::kTower;
  else if (what == "scene")
    v.frame = CameraView::Frame::kScene;
  else {
    *why =
        "workspace, tower or scene (optionally :front, :back, :left, :right, :top or "
        ":three-quarter), a direction alone, or AZ,EL,DIST,X,Y,Z expected, got '" +
        text + "'";
    return false;
  }
  if (!direction.empty() || colon != std::string::npos) {
    const Direction* d = findDirection(direction);
    if (!d) {
      *why =
          "the direction after ':' must be three-quarter, front, back, left, right or top, "
          "got '" +
          direction + "'";
      return false;
    }
    v.azimuth = d->azimuth;
    v.elevation = d->elevation;
  }
  *view = v;
  return true;
}

render::Camera cameraFor(const CameraView& view, const std::vector<Eigen::Vector3f>& points,
                         float aspect) {
  render::Camera c;
  c.azimuth = view.azimuth;
  c.elevation = view.elevation;
  if (view.frame == CameraView::Frame::kPose) {
    c.distance = view.distance;
    c.target = view.target;
    return c;
  }
  c.fit(points, aspect, 0.06f);
  return c;
}

}  // namespace lgp::ui
