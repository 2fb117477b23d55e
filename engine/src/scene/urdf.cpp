// URDF robots: the only file that includes urdfdom and the TinyXML it reads with. urdfdom only
// logs a mistake and returns null (or silently drops the element: a bad <collision> empties its
// link), so TinyXML's parse of the same text comes first and checks everything urdfdom reads,
// with the line of each element; urdfdom then reads the checked text into its model, which
// becomes the scene's robot links (urdf.hpp has the mapping).
#include "lgp/scene/urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <unordered_map>

#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/geom/shape.hpp"
#include "lgp/scene/limits.hpp"
#include "source_map.hpp"

namespace lgp::scene {
namespace {

namespace fs = std::filesystem;

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string num(double x) { return detail::formatNumber(x); }

// A number as urdfdom reads one (the classic locale's >>): leading blanks skipped, then the
// whole text must be the number. Finite numbers only.
bool parseDouble(std::string_view s, double* x) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) return false;
  }
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), *x);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(*x);
}

// urdfdom collects its error messages through console_bridge; the handler is global state,
// hence the lock. Only errors are kept (its warnings, e.g. an undefined material, are not).
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& consoleMutex() {
  static std::mutex m;
  return m;
}

// The elements of one <link> or <joint>, as the file has them.
struct XmlLink {
  const TiXmlElement* element = nullptr;
  std::string name;
  std::vector<const TiXmlElement*> visuals, collisions;
  std::vector<bool> visualHasColour;  // per visual: its material gives an rgba
  int parentJoint = -1;               // index into joints_, -1: none (the root)
};

struct XmlJoint {
  const TiXmlElement* element = nullptr;
  std::string name, type, parent, child;
  int childLink = -1, parentLink = -1;  // indices into links_
};

class UrdfReader {
 public:
  explicit UrdfReader(const std::string& path) : file_(path) {
    std::error_code ec;  // the file's own directory, also for a bare file name
    dir_ = fs::absolute(fs::path(path), ec).parent_path().lexically_normal();
  }

  std::vector<RobotLink> read(const std::string& text, const Pose& basePose) {
    checkText(text, file_, kMaxUrdfBytes);
    doc_.SetTabSize(1);
    doc_.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc_.Error())
      throw InputError(file_, doc_.ErrorRow(), 0, "",
                       "malformed XML: " + printable(doc_.ErrorDesc(), 200));
    robot_ = doc_.FirstChildElement("robot");
    if (!robot_) {
      const TiXmlElement* root = doc_.RootElement();
      fail(root, root ? "the document's element is <" + printable(root->ValueStr()) +
                            ">: a URDF file has one <robot> element"
                      : "the file has no <robot> element: it is not a URDF file");
    }
    checkRobot();
    checkMaterials();
    for (const TiXmlElement* e = robot_->FirstChildElement("link"); e;
         e = e->NextSiblingElement("link"))
      checkLink(e);
    if (links_.empty()) fail(robot_, "the robot has no <link>");
    for (const TiXmlElement* e = robot_->FirstChildElement("joint"); e;
         e = e->NextSiblingElement("joint"))
      checkJoint(e);
    for (XmlJoint& j : joints_) resolveLinks(j);
    checkMimics();
    checkTree();
    const urdf::ModelInterfaceSharedPtr model = parseWithUrdfdom(text);
    return links(*model, basePose);
  }

 private:
  [[noreturn]] void fail(const TiXmlNode* at, const std::string& message) const {
    throw InputError(file_, at ? at->Row() : 0, 0, "", message);
  }

  // "link 'arm'", "joint 'j2'": who a message is about.
  static std::string who(const char* kind, const std::string& name) {
    return std::string(kind) + " '" + printable(name, 60) + "'";
  }

  const char* required(const TiXmlElement* e, const char* name, const std::string& owner) const {
    const char* v = e->Attribute(name);
    if (!v) fail(e, owner + "<" + e->ValueStr() + "> has no '" + name + "' attribute");
    return v;
  }

  // One number, read as urdfdom reads it (parseDouble); `fallback` where the attribute is absent
  // and optional.
  double number(const TiXmlElement* e, const char* name, const std::string& owner, bool need,
                double fallback = 0) const {
    const char* v = need ? required(e, name, owner) : e->Attribute(name);
    if (!v) return fallback;
    double x = 0;
    if (!parseDouble(v, &x))
      fail(e,
           owner + "<" + e->ValueStr() + "> " + name + " '" + printable(v) + "' is not a number");
    return x;
  }

  // n numbers separated by spaces (urdfdom's Vector3::init and Color::init split on ' ' only).
  std::vector<double> numbers(const TiXmlElement* e, const char* name, int n,
                              const std::string& owner) const {
    const char* v = e->Attribute(name);
    std::vector<double> out;
    const std::string s = v ? v : "";
    size_t start = 0;
    bool ok = true;
    while (start <= s.size()) {
      size_t end = s.find(' ', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) {
        double x = 0;
        if (!parseDouble(std::string_view(s).substr(start, end - start), &x)) ok = false;
        out.push_back(x);
      }
      start = end + 1;
    }
    if (!ok || static_cast<int>(out.size()) != n)
      fail(e, owner + "<" + e->ValueStr() + "> " + name + " '" + printable(s) + "' is not " +
                  std::to_string(n) + " numbers separated by spaces");
    return out;
  }

  void checkOrigin(const TiXmlElement* parent, const std::string& owner) const {
    if (const TiXmlElement* o = parent->FirstChildElement("origin")) {
      if (o->Attribute("xyz")) numbers(o, "xyz", 3, owner);
      if (o->Attribute("rpy")) numbers(o, "rpy", 3, owner);
    }
  }

  void checkRobot() {
    const char* name = robot_->Attribute("name");
    if (!name) fail(robot_, "<robot> has no 'name' attribute");
    if (const char* v = robot_->Attribute("version"); v && std::string(v) != "1.0")
      fail(robot_, "<robot> version '" + printable(v) + "': urdfdom reads URDF version 1.0 only");
    // xacro macros are not URDF: urdfdom would skip them and read a robot without their links.
    std::vector<const TiXmlElement*> stack{robot_};
    while (!stack.empty()) {
      const TiXmlElement* e = stack.back();
      stack.pop_back();
      if (e->ValueStr().rfind("xacro:", 0) == 0)
        fail(e, "<" + printable(e->ValueStr()) +
                    "> is a xacro macro: this is a xacro file, not URDF; expand it first "
                    "(xacro robot.urdf.xacro > robot.urdf)");
      for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        stack.push_back(c);
    }
  }

  // rgba: four numbers in [0, 1].
  void checkColour(const TiXmlElement* material, const std::string& owner) const {
    const TiXmlElement* c = material->FirstChildElement("color");
    if (!c || !c->Attribute("rgba")) return;
    for (double x : numbers(c, "rgba", 4, owner))
      if (x < 0 || x > 1)
        fail(c, owner + "<color> rgba '" + printable(c->Attribute("rgba")) +
                    "': each component lies in [0, 1]");
  }

  static bool hasColour(const TiXmlElement* material) {
    const TiXmlElement* c = material->FirstChildElement("color");
    return c && c->Attribute("rgba");
  }

  void checkMaterials() {
    for (const TiXmlElement* m = robot_->FirstChildElement("material"); m;
         m = m->NextSiblingElement("material")) {
      const char* name = m->Attribute("name");
      if (!name) fail(m, "<material> has no 'name' attribute");
      const std::string owner = who("material", name) + ": ";
      checkColour(m, owner);
      const TiXmlElement* t = m->FirstChildElement("texture");
      if (!hasColour(m) && !(t && t->Attribute("filename")))
        fail(m, owner + "a material of the robot needs a <color rgba> or a <texture filename>");
      if (!materialColour_.emplace(name, hasColour(m)).second)
        fail(m, owner + "a second material of this name (material names are unique)");
    }
  }

  void checkLink(const TiXmlElement* e) {
    const char* n = e->Attribute("name");
    if (!n) fail(e, "<link> has no 'name' attribute");
    const std::string name = n;
    const std::string owner = who("link", name) + ": ";
    if (name.size() > kMaxNameLength)
      fail(e, owner + "the name is " + std::to_string(name.size()) +
                  " characters long; the limit is " + std::to_string(kMaxNameLength));
    if (!detail::isIdentifier(name))
      fail(e, who("link", name) +
                  ": a link name starts with a letter and has only letters, digits, '_' and '-' "
                  "(link names become frame names and PDDL constants of the scene)");
    const std::string key = lowercase(name);
    if (const auto it = linkKeys_.find(key); it != linkKeys_.end()) {
      const XmlLink& first = links_[it->second];
      fail(e, owner + "a second link of this name (the first at line " +
                  std::to_string(first.element->Row()) + ")" +
                  (first.name == name ? "" : "; link names are compared ignoring case"));
    }
    XmlLink l;
    l.element = e;
    l.name = name;
    if (const TiXmlElement* in = e->FirstChildElement("inertial")) {
      checkOrigin(in, owner + "<inertial> ");
      const TiXmlElement* mass = in->FirstChildElement("mass");
      if (!mass) fail(in, owner + "<inertial> has no <mass>");
      number(mass, "value", owner, true);
      const TiXmlElement* inertia = in->FirstChildElement("inertia");
      if (!inertia) fail(in, owner + "<inertial> has no <inertia>");
      for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        number(inertia, a, owner, true);
    }
    int k = 0;
    for (const TiXmlElement* v = e->FirstChildElement("visual"); v;
         v = v->NextSiblingElement("visual"), ++k) {
      const std::string vOwner = owner + "<visual> " + std::to_string(k + 1) + ": ";
      checkGeometry(v, vOwner);
      bool colour = false;
      if (const TiXmlElement* m = v->FirstChildElement("material")) {
        const char* mn = m->Attribute("name");
        if (!mn) fail(m, vOwner + "<material> has no 'name' attribute");
        checkColour(m, vOwner);
        // urdfdom takes the material of this name that it knows (the robot's, or an earlier
        // visual's inline one), else this inline definition, which it then knows by its name; a
        // reference to no material has no colour (urdfdom only warns).
        const auto it = materialColour_.find(mn);
        if (it != materialColour_.end()) {
          colour = it->second;
        } else {
          colour = hasColour(m);
          const TiXmlElement* t = m->FirstChildElement("texture");
          if (colour || (t && t->Attribute("filename"))) materialColour_.emplace(mn, colour);
        }
      }
      l.visuals.push_back(v);
      l.visualHasColour.push_back(colour);
    }
    k = 0;
    for (const TiXmlElement* c = e->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision"), ++k) {
      checkGeometry(c, owner + "<collision> " + std::to_string(k + 1) + ": ");
      l.collisions.push_back(c);
    }
    linkKeys_.emplace(key, links_.size());
    linkIndex_.emplace(name, links_.size());
    links_.push_back(std::move(l));
  }

  double positive(const TiXmlElement* e, const char* name, const std::string& owner) const {
    const double x = number(e, name, owner, true);
    if (!(x > 0))
      fail(e, owner + "<" + e->ValueStr() + "> " + name + " " + num(x) +
                  ": sizes are positive numbers of metres");
    return x;
  }

  void checkGeometry(const TiXmlElement* e, const std::string& owner) const {
    checkOrigin(e, owner);
    const TiXmlElement* g = e->FirstChildElement("geometry");
    if (!g) fail(e, owner + "<" + e->ValueStr() + "> has no <geometry>");
    const TiXmlElement* s = g->FirstChildElement();
    if (!s)
      fail(g, owner + "<geometry> has no shape: expected <box>, <cylinder>, <sphere> or <mesh>");
    const std::string& type = s->ValueStr();
    if (type == "box") {
      if (!s->Attribute("size")) fail(s, owner + "<box> has no 'size' attribute");
      for (double x : numbers(s, "size", 3, owner))
        if (!(x > 0))
          fail(s, owner + "<box> size '" + printable(s->Attribute("size")) +
                      "': sizes are positive numbers of metres");
    } else if (type == "cylinder") {
      positive(s, "radius", owner);
      positive(s, "length", owner);
    } else if (type == "sphere") {
      positive(s, "radius", owner);
    } else if (type == "mesh") {
      required(s, "filename", owner);
      if (s->Attribute("scale"))
        for (double x : numbers(s, "scale", 3, owner))
          if (!(x > 0))
            fail(s, owner + "<mesh> scale '" + printable(s->Attribute("scale")) +
                        "': the factors must be positive");
    } else {
      fail(s, owner + "unknown geometry <" + printable(type) +
                  ">: expected <box>, <cylinder>, <sphere> or <mesh>");
    }
  }

  void checkJoint(const TiXmlElement* e) {
    const char* n = e->Attribute("name");
    if (!n) fail(e, "<joint> has no 'name' attribute");
    XmlJoint j;
    j.element = e;
    j.name = n;
    const std::string owner = who("joint", j.name) + ": ";
    if (const auto it = jointIndex_.find(j.name); it != jointIndex_.end())
      fail(e, owner + "a second joint of this name (the first at line " +
                  std::to_string(joints_[it->second].element->Row()) + ")");
    const char* type = e->Attribute("type");
    if (!type) fail(e, owner + "<joint> has no 'type' attribute");
    j.type = type;
    static const std::vector<std::string> kTypes = {"revolute", "continuous", "prismatic",
                                                    "fixed",    "floating",   "planar"};
    if (std::find(kTypes.begin(), kTypes.end(), j.type) == kTypes.end()) {
      const std::string close = detail::closestMatch(j.type, kTypes);
      fail(e, owner + "unknown joint type '" + printable(j.type) + "'" +
                  (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                  "; expected revolute, continuous, prismatic, fixed, floating or planar");
    }
    checkOrigin(e, owner);
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* p = e->FirstChildElement(end);
      if (!p) fail(e, owner + "<joint> has no <" + end + " link=...>");
      (std::string(end) == "parent" ? j.parent : j.child) = required(p, "link", owner);
    }
    const bool moves = j.type != "fixed" && j.type != "floating";
    if (const TiXmlElement* a = e->FirstChildElement("axis"); a && moves) {
      required(a, "xyz", owner);  // urdfdom leaves the axis zero without it
      const std::vector<double> xyz = numbers(a, "xyz", 3, owner);
      if (Vec3(xyz[0], xyz[1], xyz[2]).norm() < 1e-9)
        fail(a, owner + "<axis> xyz '" + printable(a->Attribute("xyz")) +
                    "': the axis must not be zero");
    }
    const TiXmlElement* limit = e->FirstChildElement("limit");
    if (!limit && (j.type == "revolute" || j.type == "prismatic"))
      fail(e, owner + "a " + j.type +
                  " joint needs <limit lower=... upper=... effort=... velocity=...>");
    if (limit) {
      const double lower = number(limit, "lower", owner, false, 0);
      const double upper = number(limit, "upper", owner, false, 0);
      for (const char* a : {"effort", "velocity"})
        if (number(limit, a, owner, true) < 0)
          fail(limit, owner + "<limit> " + a + " " + num(number(limit, a, owner, true)) +
                          " is negative (0 means no limit)");
      if ((j.type == "revolute" || j.type == "prismatic") && lower > upper)
        fail(limit, owner + "<limit> lower " + num(lower) + " > upper " + num(upper));
    }
    if (const TiXmlElement* m = e->FirstChildElement("mimic")) {
      required(m, "joint", owner);
      number(m, "multiplier", owner, false);
      number(m, "offset", owner, false);
      if (j.type != "revolute" && j.type != "continuous" && j.type != "prismatic")
        fail(m, owner + "a " + j.type +
                    " joint cannot <mimic> another (only revolute, continuous and prismatic "
                    "joints can)");
    }
    if (const TiXmlElement* d = e->FirstChildElement("dynamics")) {
      if (!d->Attribute("damping") && !d->Attribute("friction"))
        fail(d, owner + "<dynamics> has neither 'damping' nor 'friction'");
      number(d, "damping", owner, false);
      number(d, "friction", owner, false);
    }
    if (const TiXmlElement* s = e->FirstChildElement("safety_controller")) {
      number(s, "k_velocity", owner, true);
      for (const char* a : {"soft_lower_limit", "soft_upper_limit", "k_position"})
        number(s, a, owner, false);
    }
    if (const TiXmlElement* c = e->FirstChildElement("calibration"))
      for (const char* a : {"rising", "falling"}) number(c, a, owner, false);
    jointIndex_.emplace(j.name, joints_.size());
    joints_.push_back(std::move(j));
  }

  void resolveLinks(XmlJoint& j) {
    const std::string owner = who("joint", j.name) + ": ";
    std::vector<std::string> names;
    for (const XmlLink& l : links_) names.push_back(l.name);
    for (const char* end : {"parent", "child"}) {
      const bool parent = std::string(end) == "parent";
      const std::string& link = parent ? j.parent : j.child;
      const auto it = linkIndex_.find(link);
      if (it == linkIndex_.end()) {
        const std::string close = detail::closestMatch(link, names);
        fail(j.element->FirstChildElement(end),
             owner + "its " + end + " link '" + printable(link) + "' does not exist" +
                 (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                 ": every link a joint names needs its own <link name=...>");
      }
      (parent ? j.parentLink : j.childLink) = static_cast<int>(it->second);
    }
    if (j.parentLink == j.childLink)
      fail(j.element, owner + "its parent and child are the same link '" + j.child + "'");
    XmlLink& child = links_[static_cast<size_t>(j.childLink)];
    if (child.parentJoint >= 0) {
      const XmlJoint& other = joints_[static_cast<size_t>(child.parentJoint)];
      fail(j.element, owner + "link '" + child.name + "' is already the child of joint '" +
                          other.name + "' (line " + std::to_string(other.element->Row()) +
                          "): in a URDF tree every link has one parent joint");
    }
    child.parentJoint = static_cast<int>(&j - joints_.data());
  }

  void checkMimics() const {
    for (const XmlJoint& j : joints_) {
      const TiXmlElement* m = j.element->FirstChildElement("mimic");
      if (!m) continue;
      const std::string target = m->Attribute("joint");
      if (target == j.name) fail(m, who("joint", j.name) + ": it cannot <mimic> itself");
      if (!jointIndex_.count(target)) {
        std::vector<std::string> names;
        for (const XmlJoint& x : joints_) names.push_back(x.name);
        const std::string close = detail::closestMatch(target, names);
        fail(m, who("joint", j.name) + ": <mimic> joint '" + printable(target) +
                    "' does not exist" + (close.empty() ? "" : " (did you mean '" + close + "'?)"));
      }
    }
  }

  // One root; every link reachable from it (a loop leaves its links rootless and unreached).
  void checkTree() {
    for (size_t i = 0; i < links_.size(); ++i) {
      if (links_[i].parentJoint >= 0) continue;
      if (root_ >= 0) {
        const XmlLink& first = links_[static_cast<size_t>(root_)];
        fail(links_[i].element, "two root links, '" + first.name + "' (line " +
                                    std::to_string(first.element->Row()) + ") and '" +
                                    links_[i].name +
                                    "': no joint has either as its child; a URDF robot is one "
                                    "tree (connect them with a joint)");
      }
      root_ = static_cast<int>(i);
    }
    if (root_ < 0) {
      // Every link has a parent: follow parents from the first link until one repeats.
      fail(loopJoint(0), "the joints form a loop (" + loopText(0) +
                             "): no link is the root; a URDF robot is a tree");
    }
    std::vector<char> reached(links_.size(), 0);
    std::vector<int> stack{root_};
    reached[static_cast<size_t>(root_)] = 1;
    while (!stack.empty()) {
      const int l = stack.back();
      stack.pop_back();
      for (const XmlJoint& j : joints_)
        if (j.parentLink == l && !reached[static_cast<size_t>(j.childLink)]) {
          reached[static_cast<size_t>(j.childLink)] = 1;
          stack.push_back(j.childLink);
        }
    }
    for (size_t i = 0; i < links_.size(); ++i)
      if (!reached[i])
        fail(loopJoint(static_cast<int>(i)),
             "the joints form a loop (" + loopText(static_cast<int>(i)) +
                 "), not connected to the root link '" + links_[static_cast<size_t>(root_)].name +
                 "': a URDF robot is a tree");
    const XmlLink& root = links_[static_cast<size_t>(root_)];
    rootIsWorld_ = root.name == "world";
    if (rootIsWorld_ && (!root.visuals.empty() || !root.collisions.empty()))
      fail(root.element,
           "link 'world': the root link 'world' is the scene's world itself and cannot have "
           "<visual> or <collision> geometry (put it on a link fixed to the world)");
    for (const XmlLink& l : links_)
      if (lowercase(l.name) == "world" && (&l != &root || l.name != "world"))
        fail(l.element, who("link", l.name) +
                            ": the name 'world' is reserved for the world frame (a URDF's root "
                            "link may be called 'world': it is then the scene's world)");
  }

  // The links on the loop that link `start` leads into, following parent joints.
  std::vector<int> loopOf(int start) const {
    std::vector<int> seen;
    int l = start;
    while (std::find(seen.begin(), seen.end(), l) == seen.end()) {
      seen.push_back(l);
      l = joints_[static_cast<size_t>(links_[static_cast<size_t>(l)].parentJoint)].parentLink;
    }
    return std::vector<int>(std::find(seen.begin(), seen.end(), l), seen.end());
  }
  std::string loopText(int start) const {
    const std::vector<int> loop = loopOf(start);
    // Parent to child: reversed parent walk.
    std::string s = links_[static_cast<size_t>(loop.front())].name;
    for (auto it = loop.rbegin(); it != loop.rend(); ++it)
      s += " -> " + links_[static_cast<size_t>(*it)].name;
    return s;
  }
  const TiXmlElement* loopJoint(int start) const {
    const std::vector<int> loop = loopOf(start);
    return joints_[static_cast<size_t>(links_[static_cast<size_t>(loop.front())].parentJoint)]
        .element;
  }

  urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text) const {
    ErrorCollector collector;
    urdf::ModelInterfaceSharedPtr model;
    {
      const std::lock_guard<std::mutex> lock(consoleMutex());
      console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
      console_bridge::useOutputHandler(&collector);
      try {
        model = urdf::parseURDF(text);
      } catch (...) {
        console_bridge::useOutputHandler(previous);
        throw;
      }
      console_bridge::useOutputHandler(previous);
    }
    if (!model) {
      std::string why;
      for (const std::string& e : collector.errors) why += (why.empty() ? "" : "; ") + e;
      fail(robot_, "urdfdom cannot read the robot: " +
                       printable(why.empty() ? "(no reason given)" : why, 400));
    }
    return model;
  }

  // ---- urdfdom's model to robot links -------------------------------------------------------

  static Pose pose(const urdf::Pose& p) {
    return Pose(Vec3(p.position.x, p.position.y, p.position.z),
                Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  }

  // A mesh filename as a path: package://NAME/rest, file://, relative or absolute.
  fs::path meshPath(const std::string& filename, const TiXmlElement* at,
                    const std::string& owner) const {
    const std::string kPackage = "package://", kFile = "file://";
    if (filename.rfind(kPackage, 0) == 0) {
      const std::string rest = filename.substr(kPackage.size());
      const size_t slash = rest.find('/');
      if (slash == std::string::npos || slash == 0)
        fail(at, owner + "<mesh> filename '" + printable(filename, 200) +
                     "': expected package://NAME/path");
      const std::string package = rest.substr(0, slash);
      const std::string inside = rest.substr(slash + 1);
      std::error_code ec;
      if (dir_.filename() == package) return (dir_ / inside).lexically_normal();
      for (fs::path d = dir_;; d = d.parent_path()) {
        if (fs::is_directory(d / package, ec)) return (d / package / inside).lexically_normal();
        if (d == d.parent_path() || d.empty()) break;
      }
      fail(at, owner + "<mesh> filename '" + printable(filename, 200) + "': no directory '" +
                   printable(package) + "' in " + printable(dir_.string(), 200) +
                   " or its ancestors (package://NAME is looked for upwards from the URDF "
                   "file's directory)");
    }
    fs::path p(filename.rfind(kFile, 0) == 0 ? filename.substr(kFile.size()) : filename);
    return (p.is_absolute() ? p : dir_ / p).lexically_normal();
  }

  LinkShape shape(const urdf::Geometry& g, const urdf::Pose& origin, const TiXmlElement* element,
                  const std::string& owner) {
    LinkShape s;
    s.local = pose(origin);
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        s.type = geom::ShapeType::kBox;
        s.size = Vec3(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        s.type = geom::ShapeType::kCylinder;
        s.size = Vec3(c.radius, c.length, 0);
        break;
      }
      case urdf::Geometry::SPHERE:
        s.type = geom::ShapeType::kSphere;
        s.size = Vec3(static_cast<const urdf::Sphere&>(g).radius, 0, 0);
        break;
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        const TiXmlElement* at = element->FirstChildElement("geometry")->FirstChildElement();
        s.type = geom::ShapeType::kMesh;
        s.scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
        const fs::path p = meshPath(m.filename, at, owner);
        s.mesh = p.string();
        const std::string is = describeNonRegularFile(s.mesh);
        if (!is.empty())
          fail(at, owner + "<mesh> filename '" + printable(m.filename, 200) + "': the file '" +
                       printable(s.mesh, 200) + "' " + is +
                       (m.filename.rfind("package://", 0) == 0 || fs::path(m.filename).is_absolute()
                            ? ""
                            : " (relative filenames start at the URDF file's directory)"));
        const auto key =
            std::make_pair(s.mesh, std::vector<double>{m.scale.x, m.scale.y, m.scale.z});
        if (const auto it = meshes_.find(key); it != meshes_.end()) {
          s.meshData = it->second;
        } else {
          try {
            s.meshData = geom::loadMesh(s.mesh, s.scale);
          } catch (const InputError& e) {
            fail(at, owner + "<mesh> filename '" + printable(m.filename, 200) + "': cannot load '" +
                         printable(s.mesh, 200) + "': " + e.message());
          }
          meshes_.emplace(key, s.meshData);
        }
        break;
      }
    }
    return s;
  }

  // URDF has no capsule; the common spelling is a cylinder followed by two spheres of its radius
  // centred at its end faces (docs/robots.md). Those three are one capsule, the same set of
  // points: one shape for FCL's capsule distance instead of three.
  static void mergeCapsules(std::vector<LinkShape>& shapes) {
    std::vector<LinkShape> out;
    auto same = [](double a, double b) {
      return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
    };
    for (size_t i = 0; i < shapes.size(); ++i) {
      const LinkShape& c = shapes[i];
      if (c.type == geom::ShapeType::kCylinder && i + 2 < shapes.size()) {
        const double r = c.size.x(), half = c.size.y() / 2;
        const Vec3 axis = c.local.rot * Vec3(0, 0, half);
        const Vec3 ends[2] = {c.local.pos + axis, c.local.pos - axis};
        const LinkShape& a = shapes[i + 1];
        const LinkShape& b = shapes[i + 2];
        auto cap = [&](const LinkShape& s, const Vec3& at) {
          return s.type == geom::ShapeType::kSphere && same(s.size.x(), r) &&
                 (s.local.pos - at).norm() <= 1e-9;
        };
        if ((cap(a, ends[0]) && cap(b, ends[1])) || (cap(a, ends[1]) && cap(b, ends[0]))) {
          LinkShape capsule = c;
          capsule.type = geom::ShapeType::kCapsule;
          capsule.size = Vec3(r, 2 * half, 0);
          out.push_back(capsule);
          i += 2;
          continue;
        }
      }
      out.push_back(c);
    }
    shapes = std::move(out);
  }

  void geometry(const urdf::Link& link, const XmlLink& xml, RobotLink& out) {
    const std::string owner = who("link", link.name) + ": ";
    for (size_t k = 0; k < link.collision_array.size(); ++k) {
      const urdf::Collision& c = *link.collision_array[k];
      out.shapes.push_back(shape(*c.geometry, c.origin, xml.collisions[k],
                                 owner + "<collision> " + std::to_string(k + 1) + ": "));
    }
    mergeCapsules(out.shapes);
    for (size_t k = 0; k < link.visual_array.size(); ++k) {
      const urdf::Visual& v = *link.visual_array[k];
      LinkShape s = shape(*v.geometry, v.origin, xml.visuals[k],
                          owner + "<visual> " + std::to_string(k + 1) + ": ");
      if (v.material && xml.visualHasColour[k]) {
        const urdf::Color& c = v.material->color;
        s.rgba = Vec4(c.r, c.g, c.b, c.a);
      }
      out.visuals.push_back(std::move(s));
    }
  }

  // The motion of a one-coordinate joint at value x (a mimic joint's fixed offset).
  static Pose motion(kin::JointType type, const Vec3& axis, double x) {
    if (type == kin::JointType::kPrismatic) return Pose::translation(x * axis.normalized());
    return Pose::rotation(Quat(Eigen::AngleAxisd(x, axis.normalized())));
  }

  std::string freshName(const std::string& base) const {
    std::string name = base;
    for (int k = 2; linkKeys_.count(lowercase(name)) || taken_.count(lowercase(name)); ++k)
      name = base + "_" + std::to_string(k);
    return name;
  }

  std::vector<RobotLink> links(const urdf::ModelInterface& model, const Pose& basePose) {
    const size_t count = links_.size() - (rootIsWorld_ ? 1 : 0);
    if (count > static_cast<size_t>(kMaxRobotLinks))
      fail(robot_, "the robot has " + std::to_string(count) + " links; the limit is " +
                       std::to_string(kMaxRobotLinks));
    std::vector<RobotLink> out;
    const XmlLink& rootXml = links_[static_cast<size_t>(root_)];
    if (!rootIsWorld_) {
      RobotLink root;
      root.name = rootXml.name;
      root.parent = "world";
      root.joint = kin::JointType::kFixed;
      root.origin = basePose;
      geometry(*model.getLink(root.name), rootXml, root);
      out.push_back(std::move(root));
    }
    // Kahn's order with the file's joint order as priority: each link after its parent.
    std::set<int> ready;
    auto release = [&](int link) {
      for (size_t j = 0; j < joints_.size(); ++j)
        if (joints_[j].parentLink == link) ready.insert(static_cast<int>(j));
    };
    release(root_);
    while (!ready.empty()) {
      const int j = *ready.begin();
      ready.erase(ready.begin());
      const XmlJoint& xj = joints_[static_cast<size_t>(j)];
      const XmlLink& xl = links_[static_cast<size_t>(xj.childLink)];
      const urdf::Joint& uj = *model.getJoint(xj.name);
      addLink(model, xj, xl, uj, basePose, out);
      release(xj.childLink);
    }
    if (out.size() > static_cast<size_t>(kMaxRobotLinks))
      fail(robot_, "the robot has " + std::to_string(out.size()) +
                       " links (after the frames planar joints add); the limit is " +
                       std::to_string(kMaxRobotLinks));
    return out;
  }

  void addLink(const urdf::ModelInterface& model, const XmlJoint& xj, const XmlLink& xl,
               const urdf::Joint& uj, const Pose& basePose, std::vector<RobotLink>& out) {
    RobotLink l;
    l.name = xl.name;
    l.parent = xj.parent;  // "world" when the root is the world: the scene's world
    l.jointName = xj.name;
    l.origin = pose(uj.parent_to_joint_origin_transform);
    if (rootIsWorld_ && xj.parent == "world") l.origin = basePose * l.origin;
    const Vec3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
    const urdf::JointLimits* limits = uj.limits.get();
    auto rates = [&] {
      if (!limits) return;
      if (limits->velocity > 0) l.maxVelocity = VecX::Constant(1, limits->velocity);
      if (limits->effort > 0) l.maxEffort = VecX::Constant(1, limits->effort);
    };
    switch (uj.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        l.joint =
            uj.type == urdf::Joint::PRISMATIC ? kin::JointType::kPrismatic : kin::JointType::kHinge;
        l.axis = axis;
        if (uj.mimic) {
          // No coupling in kin::Model: fixed where the joint is with its master at 0.
          l.origin = l.origin * motion(l.joint, axis, uj.mimic->offset);
          l.joint = kin::JointType::kFixed;
          l.axis = Vec3::UnitZ();
          break;
        }
        if (uj.type != urdf::Joint::CONTINUOUS && limits) {
          l.lower = VecX::Constant(1, limits->lower);
          l.upper = VecX::Constant(1, limits->upper);
        }
        rates();
        break;
      case urdf::Joint::FIXED:
        l.joint = kin::JointType::kFixed;
        break;
      case urdf::Joint::FLOATING:
        l.joint = kin::JointType::kFree;
        break;
      case urdf::Joint::PLANAR: {
        const Vec3 normal = axis.normalized();
        if ((normal - Vec3::UnitZ()).norm() > 1e-12) {
          // Motion in the plane normal to the axis: an extra link whose z is the axis carries the
          // joint, and the child sits on it rotated back, so its frame is the URDF's.
          const Quat R = Quat::FromTwoVectors(Vec3::UnitZ(), normal);
          RobotLink plane;
          plane.name = freshName(xl.name + "_plane");
          taken_.insert(lowercase(plane.name));
          plane.parent = l.parent;
          plane.jointName = xj.name;
          plane.joint = kin::JointType::kTransXYPhi;
          plane.origin = l.origin * Pose::rotation(R);
          out.push_back(std::move(plane));
          l.parent = out.back().name;
          l.origin = Pose::rotation(R.conjugate());
          l.joint = kin::JointType::kFixed;
          l.jointName.clear();  // the joint and its coordinates are the extra link's
        } else {
          l.joint = kin::JointType::kTransXYPhi;
        }
        break;
      }
      case urdf::Joint::UNKNOWN:
        fail(xj.element, who("joint", xj.name) + ": urdfdom read no type");
    }
    geometry(*model.getLink(xl.name), xl, l);
    out.push_back(std::move(l));
  }

  std::string file_;
  fs::path dir_;
  TiXmlDocument doc_;
  const TiXmlElement* robot_ = nullptr;
  std::vector<XmlLink> links_;
  std::vector<XmlJoint> joints_;
  std::unordered_map<std::string, size_t> linkIndex_, linkKeys_, jointIndex_;
  std::map<std::string, bool> materialColour_;  // robot-level materials: has an rgba
  std::set<std::string> taken_;                 // names of the extra planar links (lowercase)
  std::map<std::pair<std::string, std::vector<double>>,
           std::shared_ptr<const geom::TriangleMesh>>
      meshes_;  // by file and scale: a file used for visual and collision is read once
  int root_ = -1;
  bool rootIsWorld_ = false;
};

}  // namespace

std::vector<RobotLink> parseUrdf(const std::string& xmlText, const std::string& path,
                                 const Pose& basePose) {
  return UrdfReader(path).read(xmlText, basePose);
}

std::vector<RobotLink> loadUrdf(const std::string& path, const Pose& basePose) {
  return parseUrdf(readTextFile(path, kMaxUrdfBytes, "the URDF file"), path, basePose);
}

}  // namespace lgp::scene
