// The actuation of a hand as a small value apart from the immutable Scene (docs/design.md
// sections 3 and 11): per joint the tendon's moment arm, the spring's stiffness and rest angle
// and the joint damping, and the final tendon force. A design sweep changes only this value.
//
// Joint torque: tau_j = r_j alpha - k_j (theta_j - theta0_j) (the paper's A alpha - K (q - q0)).
#pragma once

#include "core/hand.h"
#include "core/types.h"

namespace graspsim {

struct Scene;

struct Actuation {
  VecX moment_arm;            // r_j (m)
  VecX stiffness;             // k_j (N m / rad)
  VecX rest;                  // theta0_j (rad)
  VecX damping;               // c_j (N m s / rad), dynamics only
  double tendon_force{0.0};   // final actuator force alpha (N)
  double torque_ratio{0.0};   // r_distal / r_proximal (0 when not set by a design)
  double stiffness_ratio{0.0};// k_distal / k_proximal (0 when not set by a design)

  int NumJoints() const { return static_cast<int>(moment_arm.size()); }
};

// The hand file's actuation; damping = each joint's own, else `default_damping`.
Actuation HandActuation(const Hand& hand, double tendon_force, double default_damping = 0.0);
// The scene's actuation: its hand's, its quasistatic.tendon_force, its dynamics.joint_damping.
Actuation SceneActuation(const Scene& scene);

// r_j = torque_ratio r_root and k_j = stiffness_ratio k_root for every joint of a finger after
// its first (docs/design.md section 3's design ratios).
Actuation WithDesignRatios(const Hand& hand, Actuation actuation, double torque_ratio,
                           double stiffness_ratio);

// theta0, clamped to the joint limits.
VecX RestPosture(const Hand& hand, const Actuation& actuation);
// The unobstructed posture at tendon force alpha: clamp(theta0 + r alpha / k).
VecX FreePosture(const Hand& hand, const Actuation& actuation, double alpha);
// Joint torques from tendon and springs: r alpha - k (q - theta0).
VecX ActuationTorque(const Actuation& actuation, double alpha, const VecX& q);

}  // namespace graspsim
