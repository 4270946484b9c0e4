// The object's weight carried through the hand's compliance (docs/design.md section 14, "The
// weight through the compliance"): after the closing, the final contacts with their final QP
// forces are loaded with a multiple of the object's weight, and the settled equilibrium is found.
//
// Model (linearised compliant grasp, small displacements from the closed posture):
//   - the object is rigid; its displacement x_o = (d, phi) (translation at the com, rotation
//     vector) moves a contact point by d + phi x (p_i - com);
//   - the tendon force is fixed; every joint upstream of a contact is compliant through its spring,
//     its torque changes by -k_j dq_j; a joint resting on a stop is held there (dq_j = 0);
//   - each contact is a spring of stiffness k_c in every direction between the link's point and the
//     object's point, preloaded by its final QP force c0_i: the trial force is
//     c_i = c0_i + k_c (J_i dq - d - phi x (p_i - com));
//   - unilateral Coulomb friction by return mapping on that trial force: a trial normal force <= 0
//     opens the contact (c_i = 0); a trial tangential force outside the linearised cone (the k-gon
//     of the QP's friction edges) slides it, c_i = f_n (n_i + mu_i(t) t) with t the trial force's
//     tangential direction and mu_i(t) the k-gon's radius along t; otherwise the contact sticks.
// Equilibrium of the object (weight lambda m g along world -z, in the object frame, at the com)
// and of the compliant joints is a linear system for a given set of modes and slide directions;
// the modes are iterated to a fixed point. No fixed point, a mechanism the load moves (the
// system is singular in a loaded direction), or a settled displacement beyond the held criterion
// of the dynamic check (translation or rotation) means the grasp does not hold that load.
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {

// One contact of the loaded grasp, in the object frame.
struct WeightContact {
  Vec3 point{Vec3::Zero()};
  Vec3 normal{Vec3::UnitZ()};  // unit, into the object
  double mu{1.0};
  Vec3 preload{Vec3::Zero()};  // force on the object before the load (N): the final QP's
  Mat3X jacobian;              // 3 x num_joints: the link point's motion per joint angle (m/rad); zero for the palm
};

struct WeightProblem {
  std::vector<WeightContact> contacts;
  VecX stiffness;                // k_j (N m/rad), num_joints
  std::vector<bool> compliant;   // num_joints: joint j deflects (upstream of a contact, off its stops)
  Vec3 com{Vec3::Zero()};        // object frame
  Vec3 weight{Vec3::Zero()};     // the object's weight m g as a force in the object frame (N)
  int friction_edges{8};         // k of the linearised cone
  double contact_stiffness{1e4}; // k_c (N/m)
  // The preload's unbalanced wrench (the final QP's residual o): false, it is part of the load (the
  // support that carried it while closing is gone); true, a fixed support keeps carrying it and
  // only the weight is new.
  bool residual_supported{false};
  double max_translation{0.02};  // largest settled com translation still held (m)
  double max_rotation{0.349};    // largest settled rotation still held (rad)
  double margin_cap{10.0};       // the margin's upper end (multiples of the weight)
  int max_iterations{100};       // mode iterations per load
};

enum class ContactMode { kStick, kSlide, kOpen };
const char* ContactModeName(ContactMode mode);  // "stick", "slide", "open"

// The settled state under one load.
struct WeightState {
  bool held{false};
  std::string reason;                   // why not, when not held
  Vec3 translation{Vec3::Zero()};       // com displacement (m)
  Vec3 rotation{Vec3::Zero()};          // rotation vector (rad)
  VecX joint_deflection;                // dq (rad), num_joints
  std::vector<Vec3> forces;             // settled contact forces on the object (N)
  std::vector<ContactMode> modes;
  int iterations{0};
};

// The settled equilibrium under `load` times the weight.
WeightState SettleUnderLoad(const WeightProblem& problem, double load);

struct WeightResult {
  double margin{0.0};      // largest multiple of the weight held, in [0, margin_cap]
  WeightState at_weight;   // the settled state at load 1
  int solves{0};           // SettleUnderLoad calls
};

// The settled state at the weight and the margin: holding at load 1 gives margin >= 1 and the
// bisection runs over [1, cap], otherwise over [0, 1] (to 1e-3 of the weight; one transition is
// assumed inside the interval). A grasp that holds at the cap has margin = cap.
WeightResult AnalyzeWeightHold(const WeightProblem& problem);

// The k-gon friction cone's tangential capacity per unit normal force along unit tangent t
// (the cone of FrictionEdges(normal, mu, k)): mu cos(pi/k) / cos(angle to the nearest face's middle).
double PolygonFrictionRadius(const Vec3& normal, double mu, int k, const Vec3& t);

}  // namespace graspsim
