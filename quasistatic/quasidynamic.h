// The quasi-dynamic model (quasistatic.model: quasidynamic; docs/design.md section 14, "The
// quasi-dynamic model"): the hand closes on the object and holds it while both move, by convex
// quasi-dynamic time stepping after Pang and Tedrake (ICRA 2021). Each step is one strictly
// convex QP (dense_qp.h) in the displacements of every body,
//
//   minimize  1/2 dq^T K dq - tau^T dq              joints: springs and tendons, tau = R alpha - K (q - q0)
//           + 1/2 m/h^2 |dp|^2 - f^T dp             the object's com: its mass over h^2, the weight f
//           + 1/2 dth^T I/h^2 dth                   its rotation (about the com, object axes)
//           + sum_k huber_k(D + dx)                 the closing support: a spring to the start pose
//                                                   whose force saturates at F per axis
//   subject to  phi_i + (n_i + mu t_ie)^T (v_obj,i - J_i dq) >= 0   every contact, every cone edge
//               lower <= q + dq <= upper, and a trust region on every displacement,
//
// Anitescu's relaxed cones over the contact QP's friction edges; the edge multipliers are the
// contact forces (N). Contacts (core's proximity, patches on touching pairs) are found again at
// every step. The protocol mirrors the dynamic check's (section 7): the tendon ramps with the
// support on and gravity off, then the hold with the support off, gravity on and every tendon at
// its maximum, judged by the same displacement, rotation and touching-links rule.
#pragma once

#include <vector>

#include "core/actuation.h"
#include "core/placement.h"
#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"

namespace graspsim {

// The model's constants, shared by every scene; the verdict's are the dynamic check's own.
struct QuasidynamicParams {
  double time_step{0.1};            // h (s): the object's inertia m / h^2 in the step's metric
  int ramp_steps{20};               // closing steps over which the ramp force rises to its end
  int max_settle_steps{20};         // closing steps at full force, until a step moves < settled_motion
  int max_hold_steps{30};           // hold steps at most
  double max_joint_step{0.05};      // trust region: rad per joint per step
  double max_object_step{0.005};    // trust region: m per com axis and per rotation axis times rho
  double detection_distance{0.01};  // link-object pairs closer than this enter a step (m)
  double patch_distance{0.001};     // pairs closer than this are their contact polygons (m)
  double settled_motion{1e-5};      // a step whose every point moves less than this has settled (m)
  bool hold_must_settle{false};     // true: a hold still moving after max_hold_steps is not held
  // A stable grasp is held with a hold motion (QdFigures::hold_motion) below this share of the
  // held limits: the weight, switched on at once, deflects an undamped compliant grasp up to
  // twice as far as it settles quasistatically.
  double firm_fraction{0.5};
  double hold_load{1.0};            // the hold's load in multiples of the weight
  double min_joint_stiffness{1e-3}; // floor of k_j in the step's metric (N m / rad)
  // The dynamic check's: its verdict rule (held_displacement, held_rotation_deg, held_min_links,
  // eject_displacement, drop_displacement, contact_distance, HoldFraction) and its virtual
  // support's saturation (support_travel); the rest of it is unused here.
  DynamicsOptions dynamics;
};

// One recorded state: the joint angles and the object frame in its start frame.
struct QdState {
  double alpha{0.0};  // ramp force (N)
  bool hold{false};
  VecX q;
  Pose object_in_start{Pose::Identity()};
};

struct QdRun {
  enum class Verdict { kHeld, kDropped, kEjected, kTooFewLinks, kSolverError, kNoContact };
  Verdict verdict{Verdict::kSolverError};
  std::string message;
  QdFigures figures;                 // (grasp_analysis.h) what the result reports
  std::vector<QsContact> contacts;   // final contacts within contact_distance, final object frame
  // The last step's contacts within contact_distance (at the step's start, that step's object
  // frame) and their forces on the object (N): the step QP's edge multipliers.
  std::vector<QsContact> step_contacts;
  std::vector<Vec3> forces;
  VecX final_q;
  int qp_iterations{0};              // active-set changes, all steps
  std::vector<QdState> trajectory;   // every step's state when recorded (the start first)
};

const char* QdVerdictName(QdRun::Verdict verdict);  // "held", "dropped", ...

// Runs the protocol from `placement` with `actuation` (every joint free to move; no blocking
// rule). `workspace` serves the contacts; `record` keeps the trajectory. The weight is the
// object's mass along world -z (scene.object.pose gives the object frame in the world).
QdRun SimulateQuasidynamic(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                           const Actuation& actuation, QsWorkspace* workspace,
                           const QuasidynamicParams& params = {}, bool record = false);

// The model's analysis of a placement as a QsResult (Analyze dispatches here under the model):
// held firmly (hold motion below firm_fraction) -> kStable; dropped, or held but not firmly ->
// kDropsWeight; ejected -> kPushed; fewer than two links -> kTooFewContacts; a failed step ->
// kSolverError. quality = the hold motion (smaller is firmer); epsilon of the final contacts
// (held grasps).
QsResult AnalyzeQuasidynamic(const Scene& scene, const QuasistaticOptions& options, const Placement& placement,
                             const Actuation& actuation, QsWorkspace* workspace,
                             const QuasidynamicParams& params = {});

}  // namespace graspsim
