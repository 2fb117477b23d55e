#pragma once
// Options of the physics verifier (docs/verify.md). Every default was chosen by the calibration
// tests in tests/engine/physics/ (the numbers are in docs/verify.md): they are the verifier's
// specification, so a change here must keep them passing.

#include <string>

namespace lgp::physics {

struct Options {
  // --- What is simulated ---------------------------------------------------------------------
  double seconds = 3.0;  // simulated time, s (> 0)
  // Fixed integration step for stacks of up to 20 levels, s (0 < timeStep <= 0.02); deeper
  // stacks divide it by ceil(levels / 20), at most 4 times (Report::timeStep; simulate.cpp).
  // 1/480: the 12-level column's largest excursion was 3.4 mm and 0.23 deg at 1/240 s, 0.9 mm
  // and 0.04 deg at 1/480 s, 0.25 mm at 1/1000 s (2.1 x the wall time of 1/480); the critical
  // offset 49.48, 49.8, 49.92 mm.
  double timeStep = 1.0 / 480;
  double gravity = 9.81;  // m/s^2, along -z (>= 0)
  // Coulomb friction coefficient of every contact (the combined value, not per body). 0.5:
  // dry wood on wood is 0.25-0.5 (kinetic to static); the upper end because the pieces rest,
  // and a tower that only stands on high friction should still be judged by its geometry: the
  // tipping tests do not depend on it, sliding off a tilted support does. [0, 10].
  double friction = 0.5;
  // Coefficient of restitution, [0, 1]. 0: wooden pieces barely bounce, and a bounce during the
  // first contact of touching bodies would add energy that the real tower never gets.
  double restitution = 0.0;
  // Bullet's collision margin, metres (0 < margin <= 0.01). Bullet's default of 0.04 m rounds
  // every edge by 4 cm and is thicker than a board (2 cm); 1 mm moves the tipping edge of a
  // cylinder's rim inward (measured critical offset: 49.8 mm at 1 mm, 49.58 mm at 4 mm,
  // 49.8 mm at 0.5 mm; static prediction 50 mm).
  double margin = 0.001;
  // Sequential-impulse iterations per step (Bullet: 10), >= 1. At 10 the 12-level column
  // collapsed (240 Hz); 50 holds it; 100 and 200 changed its excursion by less than 1 mm. Tall
  // stacks need more: a 41-level column (5.1 m, generated 50-object problem seed 101) with every
  // piece on its supporter's axis drifted 24.6 mm at the top in 3 s with 50 (a "fall" by the
  // 2 cm rule), 3.9 mm with 150; level 1's plan of it 4.8 mm (86 mm with 50). 150 costs about
  // 1.3x the wall time of 50.
  int solverIterations = 150;
  // A static plane at world z = 0 (the floor the tables stand on) catches what falls, so that
  // a fallen piece ends at rest in the replay. Off: pieces fall for `seconds`.
  bool floor = true;

  // --- The verdict ---------------------------------------------------------------------------
  // A free body moved when, at the end, its centre is farther than maxDisplacement (metres,
  // > 0) from where it started or its z axis has tilted more than maxTiltDegrees (degrees,
  // (0, 180)). The scene stands when no free body moved.
  double maxDisplacement = 0.02;
  double maxTiltDegrees = 10.0;

  // --- The trajectory ------------------------------------------------------------------------
  // Samples per simulated second kept in Report::trajectory (>= 0, at most 1 / timeStep); the
  // first sample is the start, the last the end. 0: only the start and the end.
  double recordHz = 60.0;

  bool IsValid(std::string* why) const;
};

}  // namespace lgp::physics
