#pragma once
// The static-equilibrium margin of a stacked end configuration: the largest shrinking of every
// contact patch at which compressive contact forces still balance every free body.
//
// The model. Every body stands upright and rests on flat faces, and the only load is gravity,
// so every contact force is vertical and compressive (no friction is needed or used). A body B
// rests on A where B's bottom face is at A's top face (within a tolerance) and their
// footprints overlap; the overlap, a convex polygon in world xy, is the contact patch. Any
// compressive pressure over a convex patch has a resultant whose centre of pressure lies in
// the patch, hence is a convex combination of its vertices: non-negative point forces at the
// vertices reach exactly the same resultants (force and moment). So the unknowns are one force
// f >= 0 per patch vertex, A pushing B up and B pushing A down, and each free body gives three
// linear equations: the vertical forces sum to its weight, and their moments about its centre
// of mass (the pose's position) vanish in x and y. Balance is the feasibility of that linear
// system, decided by GLPK's simplex on its phase-one program: a slack of either sign on every
// equation, their sum minimized; it balances when the sum is below 1e-9 (in weights of the
// heaviest body and moments of the longest arm).
//
// The margin. Shrinking by d erodes every patch by d (each edge moved inward by d); a patch
// that erodes to nothing is gone. Eroded patches nest, so feasibility is monotone in d, and the
// margin is found by bisection over [0, maxMargin]. It measures how far each centre of mass
// (with the load above it) is from the edge of the region that supports it.

#include <string>
#include <vector>

#include "lgp/core/types.hpp"
#include "lgp/physics/body.hpp"

namespace lgp::physics {

struct MarginOptions {
  // B rests on A when |bottom of B - top of A| is at most this (m, >= 0).
  double touchTolerance = 0.002;
  // The bisection stops when its bracket is at most this wide (m, in [1e-9, maxMargin]).
  double resolution = 1e-4;
  // The upper end of the searched range (m, in (0, 10]).
  double maxMargin = 0.1;
  // Sides of the regular polygon inscribed in a cylinder's face (conservative: it lies inside
  // the disc; its inradius is radius * cos(pi / circleSides)). In [3, 4096].
  int circleSides = 32;
  // m/s^2, > 0. It only scales the forces: the result does not depend on its value.
  double gravity = 9.81;

  /// False, and a sentence naming the field in *why (when why is not null), for a value
  /// outside the ranges above.
  bool IsValid(std::string* why) const;
};

/// Body `upper` rests on body `lower` (indices into the input); `patch` is the full contact
/// patch, a convex counter-clockwise polygon in world xy, metres.
struct Contact {
  int lower = -1, upper = -1;
  std::vector<Vec2> patch;
};

struct MarginResult {
  // Compressive forces on the full patches balance every free body.
  bool equilibrium = false;
  // The largest shrink (m) at which they still do, to within options.resolution below the
  // true value; maxMargin when balance holds over the whole range; 0 when only the full
  // patches balance; -1 when not in equilibrium at all (or the input was rejected).
  double margin = -1;
  // The body whose balance fails first: at the smallest shrink the bisection found infeasible
  // (within resolution above the margin; the full patches when not in equilibrium), the free
  // bodies are ordered from the top down (bottom height descending, then input order), and
  // this is the first body k of that order such that the bodies up to and including k cannot
  // all be balanced while every body after k is held fixed (its own equations dropped, so it
  // pushes back as hard as needed). Empty when balance holds up to maxMargin, when some body
  // is unsupported, or when the input was rejected.
  std::string limiting;
  // Every pair in contact with at least one free body, ordered by (upper, lower).
  std::vector<Contact> contacts;
  // Free bodies with no contact below them, and bodies of any mass that are not upright (their
  // z axis more than 1 degree from the world z axis; they take part in no contact). Any of
  // them means no equilibrium. Input order.
  std::vector<int> unsupported;
  // Why the input was rejected (empty bodies, a non-finite pose or size, a negative mass, a
  // mesh without vertices); empty when it was accepted.
  std::string message;
};

/// The equilibrium margin of `bodies` (mass 0: fixed supports, never balanced). Footprints:
/// a box's rotated rectangle, a cylinder's inscribed polygon (circleSides), a mesh's convex
/// hull (xy) of the vertices within 1 mm of its bottom (or top); spheres and capsules have no
/// flat face and carry nothing. Deterministic. Bad bodies give equilibrium = false with
/// `message` set; invalid options throw std::invalid_argument.
MarginResult equilibriumMargin(const std::vector<Body>& bodies, const MarginOptions& options = {});

/// The contacts of MarginResult::contacts alone (no balance is solved): every pair where an
/// upright body rests on another and one of them is free. Empty for invalid bodies; invalid
/// options throw std::invalid_argument.
std::vector<Contact> restingContacts(const std::vector<Body>& bodies,
                                     const MarginOptions& options = {});

/// The number of free bodies in the longest chain of restingContacts, each resting on the
/// next: 1 for pieces on a table, 12 for a 12-level column; 0 without free bodies. A body
/// supported by two others counts the longer chain below it.
int stackLevels(const std::vector<Body>& bodies, const MarginOptions& options = {});

}  // namespace lgp::physics
