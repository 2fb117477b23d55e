#include "lgp/core/magnitudes.hpp"

#include <cstdio>

namespace lgp::magnitudes {
namespace {

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string within(double x, double lo, double hi, const char* unit) {
  if (x >= lo && x <= hi) return "";
  return "must be between " + num(lo) + " and " + num(hi) + " " + unit + ", got " + num(x);
}

}  // namespace

std::string lengthProblem(double x) { return within(x, kMinLength, kMaxLength, "m"); }
std::string coordinateProblem(double x) { return within(x, -kMaxCoordinate, kMaxCoordinate, "m"); }
std::string massProblem(double x) { return within(x, kMinMass, kMaxMass, "kg"); }
std::string densityProblem(double x) { return within(x, kMinDensity, kMaxDensity, "kg/m^3"); }

}  // namespace lgp::magnitudes
