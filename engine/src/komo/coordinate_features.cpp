// Features of the coordinates themselves (no kinematics): finite-difference accelerations and
// velocities, the in-hand rigidity, homing, linear constraints, the quaternion gauge.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "lgp/komo/feature.hpp"

namespace lgp::komo {

namespace {

std::vector<int> resolve(const std::vector<int>& coords, int nq) {
  if (coords.empty()) {
    std::vector<int> all(nq);
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  for (int k : coords)
    if (k < 0 || k >= nq)
      throw std::invalid_argument("komo feature: coordinate " + std::to_string(k) + " outside 0.." +
                                  std::to_string(nq - 1));
  return coords;
}

void checkUnique(std::vector<int> coords, const char* what) {
  std::sort(coords.begin(), coords.end());
  if (std::adjacent_find(coords.begin(), coords.end()) != coords.end())
    throw std::invalid_argument(std::string("komo::") + what + ": duplicate coordinate");
}

// sum_j c_j x_{t-order+j}[k] / dt^power for each k: one row per coordinate touching exactly
// (j, k) for j = 0..order.
class FiniteDifference final : public Feature {
 public:
  FiniteDifference(std::string name, int order, int power, std::vector<int> coords)
      : name_(std::move(name)), order_(order), power_(power), coords_(std::move(coords)) {
    checkUnique(coords_, name_.c_str());
  }
  std::string name() const override { return name_; }
  int order() const override { return order_; }
  void pattern(const SliceView& v, Pattern& p) const override {
    for (int k : resolve(coords_, v.nq)) {
      p.beginRow();
      for (int j = 0; j <= order_; ++j) p.add(j, k);
    }
  }
  void evaluate(const SliceView& v, const Pattern& p, double* phi, double* jac) const override {
    // Coefficients of x_{t-order}, ..., x_t.
    static constexpr double kCoef[3][3] = {{1, 0, 0}, {-1, 1, 0}, {1, -2, 1}};
    const double* c = kCoef[order_];
    double s = 1.0;
    for (int i = 0; i < power_; ++i) s /= v.dt;
    const int n = p.rows();
    for (int r = 0; r < n; ++r) {
      const int k = p.cols()[p.rowBegin(r)] % v.nq;
      double value = 0.0;
      for (int j = 0; j <= order_; ++j) value += c[j] * v.q[j][k];
      phi[r] = s * value;
      if (jac)
        for (int j = 0; j <= order_; ++j) *jac++ = s * c[j];
    }
  }

 private:
  std::string name_;
  int order_, power_;
  std::vector<int> coords_;
};

// +-(finite difference of order o) / dt^o - limit_k: rows 2i (+) and 2i + 1 (-) for coords[i].
class RateLimit final : public Feature {
 public:
  RateLimit(std::string name, int order, std::vector<int> coords, VecX limits)
      : name_(std::move(name)),
        order_(order),
        coords_(std::move(coords)),
        limits_(std::move(limits)) {
    if (coords_.empty()) throw std::invalid_argument("komo::" + name_ + ": no coordinates");
    checkUnique(coords_, name_.c_str());
    if (limits_.size() != static_cast<Eigen::Index>(coords_.size()))
      throw std::invalid_argument("komo::" + name_ + ": one limit per coordinate");
    for (Eigen::Index i = 0; i < limits_.size(); ++i)
      if (!std::isfinite(limits_[i]) || !(limits_[i] > 0))
        throw std::invalid_argument("komo::" + name_ + ": limits must be finite and > 0");
  }
  std::string name() const override { return name_; }
  int order() const override { return order_; }
  void pattern(const SliceView& v, Pattern& p) const override {
    resolve(coords_, v.nq);
    for (int k : coords_)
      for (int sign = 0; sign < 2; ++sign) {
        p.beginRow();
        for (int j = 0; j <= order_; ++j) p.add(j, k);
      }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    static constexpr double kCoef[3][3] = {{1, 0, 0}, {-1, 1, 0}, {1, -2, 1}};
    const double* c = kCoef[order_];
    const double s = order_ == 1 ? 1.0 / v.dt : 1.0 / (v.dt * v.dt);
    for (size_t i = 0; i < coords_.size(); ++i) {
      const int k = coords_[i];
      double rate = 0.0;
      for (int j = 0; j <= order_; ++j) rate += c[j] * v.q[j][k];
      rate *= s;
      for (const double sign : {1.0, -1.0}) {
        *phi++ = sign * rate - limits_[static_cast<Eigen::Index>(i)];
        if (jac)
          for (int j = 0; j <= order_; ++j) *jac++ = sign * s * c[j];
      }
    }
  }

 private:
  std::string name_;
  int order_;
  std::vector<int> coords_;
  VecX limits_;
};

// A x_t[coords] - b; homing is A = I.
class Linear final : public Feature {
 public:
  Linear(std::string name, std::vector<int> coords, MatX A, VecX b)
      : name_(std::move(name)), coords_(std::move(coords)), A_(std::move(A)), b_(std::move(b)) {
    if (coords_.empty()) throw std::invalid_argument("komo::" + name_ + ": no coordinates");
    checkUnique(coords_, name_.c_str());
    if (A_.cols() != static_cast<Eigen::Index>(coords_.size()) || A_.rows() != b_.size())
      throw std::invalid_argument("komo::" + name_ + ": A must be m x coords, b of size m");
    if (!A_.allFinite() || !b_.allFinite())
      throw std::invalid_argument("komo::" + name_ + ": A and b must be finite");
    // Columns in ascending coordinate order, A's columns permuted alike.
    perm_.resize(coords_.size());
    std::iota(perm_.begin(), perm_.end(), 0);
    std::sort(perm_.begin(), perm_.end(), [&](int a, int c) { return coords_[a] < coords_[c]; });
  }
  std::string name() const override { return name_; }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    resolve(coords_, v.nq);  // throws for a coordinate outside the layout
    for (Eigen::Index r = 0; r < A_.rows(); ++r) {
      p.beginRow();
      for (int i : perm_) p.add(0, coords_[i]);
    }
  }
  void evaluate(const SliceView& v, const Pattern&, double* phi, double* jac) const override {
    const double* q = v.q[0];
    for (Eigen::Index r = 0; r < A_.rows(); ++r) {
      double value = -b_[r];
      for (size_t i = 0; i < coords_.size(); ++i) value += A_(r, i) * q[coords_[i]];
      phi[r] = value;
      if (jac)
        for (int i : perm_) *jac++ = A_(r, i);
    }
  }

 private:
  std::string name_;
  std::vector<int> coords_;
  MatX A_;
  VecX b_;
  std::vector<int> perm_;
};

// |q|^2 - 1 of every quaternion of the model.
class QuaternionNorm final : public Feature {
 public:
  std::string name() const override { return "quaternionNorm"; }
  int order() const override { return 0; }
  void pattern(const SliceView& v, Pattern& p) const override {
    for (int k : quaternionStarts(v.modelAt(0))) {
      p.beginRow();
      for (int i = 0; i < 4; ++i) p.add(0, k + i);
    }
  }
  void evaluate(const SliceView& v, const Pattern& p, double* phi, double* jac) const override {
    const double* q = v.q[0];
    for (int r = 0; r < p.rows(); ++r) {
      const int k = p.cols()[p.rowBegin(r)];
      phi[r] = q[k] * q[k] + q[k + 1] * q[k + 1] + q[k + 2] * q[k + 2] + q[k + 3] * q[k + 3] - 1.0;
      if (jac)
        for (int i = 0; i < 4; ++i) *jac++ = 2.0 * q[k + i];
    }
  }

  static std::vector<int> quaternionStarts(const kin::Model& m) {
    std::vector<int> out;
    for (const kin::Frame& f : m.frames()) {
      if (f.joint.type == kin::JointType::kBall) out.push_back(f.joint.qIndex);
      if (f.joint.type == kin::JointType::kFree) out.push_back(f.joint.qIndex + 3);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
};

}  // namespace

FeaturePtr acceleration(std::vector<int> coords) {
  return std::make_shared<FiniteDifference>("acceleration", 2, 2, std::move(coords));
}

FeaturePtr velocity(std::vector<int> coords) {
  return std::make_shared<FiniteDifference>("velocity", 1, 1, std::move(coords));
}

FeaturePtr velocityLimit(std::vector<int> coords, VecX limits) {
  return std::make_shared<RateLimit>("velocity limit", 1, std::move(coords), std::move(limits));
}

FeaturePtr accelerationLimit(std::vector<int> coords, VecX limits) {
  return std::make_shared<RateLimit>("acceleration limit", 2, std::move(coords), std::move(limits));
}

FeaturePtr coordinateChange(std::vector<int> coords) {
  if (coords.empty()) throw std::invalid_argument("komo::coordinateChange: no coordinates");
  return std::make_shared<FiniteDifference>("coordinateChange", 1, 0, std::move(coords));
}

FeaturePtr homing(std::vector<int> coords, VecX home) {
  const int n = static_cast<int>(coords.size());
  return std::make_shared<Linear>("homing", std::move(coords), MatX::Identity(n, n),
                                  std::move(home));
}

FeaturePtr linear(std::vector<int> coords, MatX A, VecX b) {
  return std::make_shared<Linear>("linear", std::move(coords), std::move(A), std::move(b));
}

FeaturePtr quaternionNorm() { return std::make_shared<QuaternionNorm>(); }

}  // namespace lgp::komo
