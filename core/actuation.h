// The actuation of a hand as a small value apart from the immutable Scene (docs/design.md
// sections 3 and 11): the tendons' moment arms R (joints x tendons) and maximum forces, per joint
// the spring's stiffness and rest angle and the joint damping. A design sweep changes only this value.
//
// Joint torques: tau = R alpha - K (q - q0) (the paper's A alpha - K (q - q0)), alpha the vector
// of tendon forces. Closing follows one ramp force s (N) from 0 to the largest maximum; each tendon
// pulls alpha_t = min(s, max_t), so a tendon stops rising at its own maximum. A one-tendon hand
// has one column and s = alpha.
#pragma once

#include <string>
#include <vector>

#include "core/hand.h"
#include "core/types.h"

namespace graspsim {

struct Scene;
struct RunOptions;  // core/run_options.h

struct Actuation {
  MatX moment_arms;           // R: r_jt (m), joints x tendons
  VecX max_forces;            // each tendon's maximum force (N)
  std::vector<std::string> tendon_names;
  VecX stiffness;             // k_j (N m / rad)
  VecX rest;                  // theta0_j (rad)
  VecX damping;               // c_j (N m s / rad), dynamics only
  double torque_ratio{0.0};   // r_distal / r_proximal (0 when not set by a design)
  double stiffness_ratio{0.0};// k_distal / k_proximal (0 when not set by a design)

  int NumJoints() const { return static_cast<int>(stiffness.size()); }
  int NumTendons() const { return static_cast<int>(max_forces.size()); }
  // The ramp force at which every tendon is at its maximum: the largest max_force (N).
  double RampEnd() const;
  // alpha_t = min(s, max_t) for ramp force s.
  VecX TendonForces(double s) const;
  // sum_t r_jt alpha_t: joint j's tendon torque (N m).
  double TendonTorque(int j, const VecX& alpha) const;
  // The same at ramp force s, alpha = TendonForces(s) (no allocation; the same sum to the bit).
  double RampTorque(int j, double s) const;
};

// The hand file's actuation; damping = each joint's own, else `default_damping`. A hand without
// `tendons` gets one tendon of max force `tendon_force` with its joints' moment arms; a hand with
// them ignores `tendon_force`.
Actuation HandActuation(const Hand& hand, double tendon_force, double default_damping = 0.0);
// The scene's actuation under the run's options: its hand's, quasistatic.tendon_force (the final
// force of both analyses) and dynamics.joint_damping.
Actuation SceneActuation(const Scene& scene, const RunOptions& options);

// r_jt = torque_ratio r_root,t (for every tendon t) and k_j = stiffness_ratio k_root for every
// joint of a finger after its first (docs/design.md section 3's design ratios).
Actuation WithDesignRatios(const Hand& hand, Actuation actuation, double torque_ratio,
                           double stiffness_ratio);

// theta0, clamped to the joint limits.
VecX RestPosture(const Hand& hand, const Actuation& actuation);
// The unobstructed posture at ramp force s: clamp(theta0 + R alpha(s) / k).
VecX FreePosture(const Hand& hand, const Actuation& actuation, double s);
// Joint torques from tendons and springs: R alpha - k (q - theta0), alpha = TendonForces(s).
VecX ActuationTorque(const Actuation& actuation, double s, const VecX& q);
// The same for a given vector of tendon forces.
VecX ActuationTorque(const Actuation& actuation, const VecX& alpha, const VecX& q);

}  // namespace graspsim
