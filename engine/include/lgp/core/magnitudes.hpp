#pragma once
// The one range policy for the physical numbers that scenes and plans carry (docs/reliability.md,
// "Numbers"). Every reader refuses a number outside its range with the field named (the scene
// validator, the plan reader), and the physics refuses a body outside them: the solvers, FCL and
// Bullet are exact only within them (a cylinder of radius 1e-100 crashed Bullet; a mass of 1e308
// overflowed the simulation to NaN).

#include <cmath>
#include <string>

namespace lgp::magnitudes {

// Lengths of bodies and shapes (sizes, radii, heights, capsule lengths): from a tenth of a
// millimetre to a kilometre.
inline constexpr double kMinLength = 1e-4;  // m
inline constexpr double kMaxLength = 1e3;   // m
// Coordinates of positions and points (frames, bodies, the end effector, joint limits): within
// 10 km of the origin.
inline constexpr double kMaxCoordinate = 1e4;  // m
// Masses of bodies and densities of their material.
inline constexpr double kMinMass = 1e-6;     // kg
inline constexpr double kMaxMass = 1e6;      // kg
inline constexpr double kMinDensity = 1e-3;  // kg/m^3
inline constexpr double kMaxDensity = 1e5;   // kg/m^3 (osmium: 2.3e4)

/// "" when kMinLength <= x <= kMaxLength, else why not ("must be between 0.0001 and 1000 m,
/// got 1e-100").
std::string lengthProblem(double x);
/// "" when |x| <= kMaxCoordinate (and finite), else why not.
std::string coordinateProblem(double x);
/// "" when kMinMass <= x <= kMaxMass, else why not.
std::string massProblem(double x);
/// "" when kMinDensity <= x <= kMaxDensity, else why not.
std::string densityProblem(double x);

}  // namespace lgp::magnitudes
