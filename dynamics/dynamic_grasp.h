// The dynamic cross-check (DESIGN.md section 7; paper section IV-A, "held against gravity"):
// the scene's hand and object in a Bullet time-stepping world, the hand closed by the same
// tendon and springs as the quasistatic model, then the support taken away and gravity turned on.
//
// World: the object frame placed at scene.object.pose; world z up, gravity along world -z. The
// hand is a fixed-base articulated body (Featherstone) at the candidate pose and never moves: an
// object grasped from above (the +z face, fingers pointing down) hangs from the hand and gravity
// pulls it along the approach, out of the hand; one grasped from below (-z face) rests in the
// palm; side grasps load the fingers in shear. This is the paper's protocol with the hand kept
// where it closed.
//
// Protocol:
//   closing (close_time, then alpha held): joint torque r_j alpha(t) - k_j (theta_j - theta0_j)
//     - c_j theta_dot_j, alpha ramped linearly from 0 to quasistatic.tendon_force.
//     support kVirtual: gravity off; the object is held toward its start pose by a spring-damper
//       whose force is clamped to quasistatic.unbalanced_threshold (N) and whose torque is
//       clamped to threshold * rho (N m): the environment's friction in the paper's argument, so
//       an unbalanced hand pushes the object away.
//     support kTable: gravity on; a static plane under the object (at its lowest point), which
//       touches the object only (the hand may be placed below the table's level).
//   hold (hold_time): the support removed, gravity on, alpha = tendon_force.
// Verdicts: kEjected when, while closing, the object moved more than eject_displacement relative
// to the palm; kHeld when at the end it moved less than held_displacement and held_rotation_deg
// relative to the palm since the hold began and touches held_min_links hand links or more;
// kDropped otherwise; kSimError on a non-finite state or a penetration deeper than
// max_penetration. Bullet stays inside dynamic_grasp.cc.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/scene.h"
#include "core/types.h"

namespace graspsim {

// What the scene does not say: verdict thresholds and modelling details (SI units).
struct DynamicsOptions {
  double gravity{9.81};              // m/s^2, along world -z (hold; closing too on a table)
  double held_displacement{0.02};    // m, com motion relative to the palm over the hold
  double held_rotation_deg{20.0};    // deg, rotation relative to the palm over the hold
  int held_min_links{2};             // hand links (palm included) touching at the end
  double eject_displacement{0.05};   // m, com motion relative to the palm while closing
  double drop_displacement{0.05};    // m, the hold stops early once the object moved this far
  double max_penetration{0.01};      // m, deeper hand-object penetration is a kSimError
  double slip_window{0.5};           // s, slip speed measured over the last slip_window
  double contact_distance{0.001};    // m, a link touches the object at a contact this close
  double margin{0.0005};             // m, Bullet collision margin of every shape
  double support_travel{0.002};      // m, offset at which the virtual support saturates
  double table_friction{0.5};        // table-object Coulomb friction (kTable)
  bool polyhedral_contacts{true};    // face contact clipping for boxes and hulls (else GJK only)
  double solver_residual{0.0};       // Bullet's least-squares residual to stop iterating early
                                     // (squared impulse, (N s)^2); 0: always solver_iterations
  bool early_exit{true};             // stop once ejected or dropped
  double approach_gap{-1.0};         // m, gap Approach leaves (SimulateCandidate); negative:
                                     // core's ApproachGap(scene), the analyzer's gap

  bool IsValid(std::string* error) const;
};

struct DynamicResult {
  enum class Verdict { kHeld, kDropped, kEjected, kSimError, kNoContact };
  Verdict verdict{Verdict::kSimError};
  std::string message;
  double displacement{0.0};      // m, object com relative to the palm over the hold
  double rotation_deg{0.0};      // deg, object relative to the palm over the hold
  double slip_speed{0.0};        // m/s, com speed relative to the palm over the last slip_window
  double close_displacement{0.0};// m, largest com motion relative to the palm while closing
  int links_touching{0};         // hand links touching the object at the end (palm included)
  std::vector<int> touching_links;  // their Hand link indices, ascending
  double max_penetration{0.0};   // m, deepest hand-object contact over the run
  int steps{0};                  // time steps taken
  double wall_seconds{0.0};      // world construction and stepping
  Pose final_object_in_palm{Pose::Identity()};  // object frame in the palm frame, at the end
  VecX final_q;                  // joint angles at the end (rad)
};

const char* VerdictName(DynamicResult::Verdict verdict);  // "held", "dropped", ...

// What a built world holds, read back from Bullet (for tests and diagnostics).
struct DynamicsWorldInfo {
  double object_mass{0.0};                      // kg, btRigidBody::getMass()
  Vec3 object_inertia{Vec3::Zero()};            // kg m^2, principal (body-frame diagonal)
  Pose object_body_in_object{Pose::Identity()}; // body (com, principal axes) in the object frame
  std::vector<Pose> link_poses;                 // hand link frames, object frame (Hand order)
  std::vector<double> link_masses;              // kg (Hand order; [0] the fixed palm)
  VecX q;                                       // Bullet's joint angles (Hand order)
};

// A workspace for many runs on one scene: the collision shapes (object hulls, link shapes) are
// built once; every run builds a fresh Bullet world over them, so runs are independent and
// repeatable. `scene` must outlive the simulator. One simulator per thread: simulators on
// different threads share nothing but Bullet's global statistics counters.
class GraspSimulator {
 public:
  explicit GraspSimulator(const Scene& scene, const DynamicsOptions& options = {});
  ~GraspSimulator();
  GraspSimulator(const GraspSimulator&) = delete;
  GraspSimulator& operator=(const GraspSimulator&) = delete;

  // Runs the protocol with the palm at `palm_in_object` (object frame), the hand at rest.
  DynamicResult Simulate(const Pose& palm_in_object);
  // Places the hand with core's Approach (kNoContact if nothing is touched), then Simulate.
  // `collision` may be null (one is built for the call).
  DynamicResult SimulateCandidate(const Candidate& candidate, CollisionWorld* collision);
  // Builds the world with the palm at `palm_in_object` and the joints at `q`, and reads it back.
  DynamicsWorldInfo Inspect(const Pose& palm_in_object, const VecX& q);

  const DynamicsOptions& options() const { return options_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DynamicsOptions options_;
};

// One-shot forms of the above (each builds the shapes anew).
DynamicResult SimulateGrasp(const Scene& scene, const Pose& palm_in_object,
                            const DynamicsOptions& options = {});
DynamicResult SimulateCandidate(const Scene& scene, const Candidate& candidate,
                                CollisionWorld* collision, const DynamicsOptions& options = {});

}  // namespace graspsim
