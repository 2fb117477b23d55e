#pragma once
// Small hand-built towers for the physics tests: a table, and pieces stacked exactly touching
// (each bottom at its supporter's top, as level 1 places them). Masses are wood (600 kg/m^3).

#include <string>
#include <vector>

#include "lgp/physics/body.hpp"

namespace lgp::physics::test {

constexpr double kWood = 600.0;    // kg/m^3
constexpr double kTableTop = 0.6;  // world z of the table's top face, metres
constexpr double kPi = 3.14159265358979323846;

// The tower3 table: 1.2 x 0.8 x 0.05 m, top at z = 0.6, centred at the origin (edges x = +-0.6).
inline Body table() {
  return {"table", geom::Shape::box(1.2, 0.8, 0.05), Pose::translation({0, 0, 0.575}), 0.0};
}

// A stack built upwards: each piece's bottom on the current top (z), centred at (x, y).
class Stack {
 public:
  Stack() { bodies_.push_back(table()); }

  // An upright cylinder whose bottom rests at the current top.
  Stack& cylinder(const std::string& name, double x, double y, double r = 0.05, double h = 0.2) {
    return add(name, geom::Shape::cylinder(r, h), x, y, h, kWood * kPi * r * r * h);
  }
  // A box (board or block) of full extents sx, sy, sz.
  Stack& box(const std::string& name, double x, double y, double sx, double sy, double sz) {
    return add(name, geom::Shape::box(sx, sy, sz), x, y, sz, kWood * sx * sy * sz);
  }
  Stack& board(const std::string& name, double x, double y) {
    return box(name, x, y, 0.3, 0.3, 0.02);
  }
  // Sets the height the next piece starts from (to put two pieces at the same level).
  Stack& at(double z) {
    top_ = z;
    return *this;
  }
  double top() const { return top_; }

  const std::vector<Body>& bodies() const { return bodies_; }
  std::vector<Body>& bodies() { return bodies_; }

 private:
  Stack& add(const std::string& name, const geom::Shape& s, double x, double y, double h,
             double mass) {
    bodies_.push_back({name, s, Pose::translation({x, y, top_ + 0.5 * h}), mass});
    top_ += h;
    return *this;
  }
  std::vector<Body> bodies_;
  double top_ = kTableTop;
};

}  // namespace lgp::physics::test
