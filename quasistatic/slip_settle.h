// Slip that settles (docs/design.md section 14, "Slip that settles"): when no contact forces
// inside the friction cones balance a blocked finger, the finger moves instead of the grasp being
// rejected. The motion is a quasistatic gradient flow: the finger's joints move along the torque
// that the least-violating contact forces leave unbalanced, measured in the springs' metric
// (dq = K^-1 r), projected so that no touching point moves into the object and no joint moves
// into the stop it rests on. This file holds the projection, a pure function; Algorithm 1
// (grasp_analysis.cc) takes the steps, re-finds the contacts and re-solves the QP.
#pragma once

#include <vector>

#include "core/types.h"

namespace graspsim {

// One step's data over the moving joints (n of them).
struct SlideProblem {
  VecX residual;   // n: unbalanced joint torque r = tau - J^T c of the least-violating forces (N m)
  VecX stiffness;  // n: joint spring stiffness k (N m / rad), all > 0
  // m x n: one row per constraint a^T dq <= 0: n_i^T J_i for a touching point (n into the
  // object), or +-e_j for a joint resting on its upper (+) or lower (-) stop.
  MatX constraints;
};

struct SlideDirection {
  VecX dq;          // n: the projected motion (rad), K^-1 r when no constraint is active
  VecX multipliers; // m: the constraints' multipliers (>= 0; > 0 on the active ones)
  int iterations{0};
};

// The K-metric projection of K^-1 r onto {dq : A dq <= 0}:
//   minimize 1/2 (dq - K^-1 r)^T K (dq - K^-1 r)  subject to  A dq <= 0,
// solved in its dual (lambda >= 0, dq = K^-1 (r - A^T lambda)) by projected Gauss-Seidel to a
// relative accuracy of `tolerance`. dq = 0 exactly when r lies in the cone spanned by the
// constraint rows: the finger is then balanced by frictionless normal forces and stops alone.
SlideDirection ProjectSlide(const SlideProblem& problem, double tolerance = 1e-12, int max_iterations = 2000);

// Slide limits (docs/design.md section 14): the largest motion of any point of a touching link in
// one step, the largest joint change in one step, the steps before the slip is called a slip
// after all, and the joint speed (rad per step) below which the finger counts as stuck.
inline constexpr double kSlideStep = 1e-3;       // m
inline constexpr double kSlideMaxJointStep = 0.05;  // rad
inline constexpr int kSlideMaxSteps = 300;
inline constexpr double kSlideStuck = 1e-7;      // rad

}  // namespace graspsim
