// The dynamic cross-check (docs/design.md section 7; paper section IV-A, "held against gravity"):
// the scene's hand and object in a time-stepping world (Bullet, MuJoCo or both, as
// dynamics.engine says), the hand closed by the same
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
//   closing (close_time, then alpha held): joint torque sum_t r_jt alpha_t(t) - k_j (theta_j -
//     theta0_j) - c_j theta_dot_j, the ramp force s ramped linearly from 0 to the largest tendon
//     maximum (one tendon: quasistatic.tendon_force) and tendon t pulling min(s, max_t).
//     support kVirtual: gravity off; the object is held toward its start pose by a spring-damper
//       whose force is clamped to quasistatic.unbalanced_threshold (N) and whose torque is
//       clamped to threshold * rho (N m): the environment's friction in the paper's argument, so
//       an unbalanced hand pushes the object away.
//     support kTable: gravity on; a static plane under the object (at its lowest point), which
//       touches the object only (the hand may be placed below the table's level).
//   hold (hold_time): the support removed, gravity on, every tendon at its maximum.
// Verdicts: kEjected when, while closing, the object moved more than eject_displacement relative
// to the palm; kHeld when at the end it moved less than held_displacement and held_rotation_deg
// relative to the palm since the hold began and touches held_min_links hand links or more;
// kDropped otherwise; kSimError on a non-finite state or a penetration deeper than
// max_penetration (dynamics/hold_verdict.h decides it from the recorded run). Each engine's
// types stay inside its adapter, dynamics/bullet/ and dynamics/mujoco/, which build their own
// shapes from the scene's engine-neutral geometry (core/geometry.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/collision.h"
#include "core/geometry.h"
#include "core/placement.h"
#include "core/scene.h"
#include "core/types.h"
#include "dynamics/dynamics_options.h"

namespace graspsim {

// What a built world holds, read back from the engine (for tests and diagnostics).
struct DynamicsWorldInfo {
  double object_mass{0.0};                      // kg, the engine's body mass
  Vec3 object_inertia{Vec3::Zero()};            // kg m^2, principal (body-frame diagonal)
  Pose object_body_in_object{Pose::Identity()}; // body (com, principal axes) in the object frame
  std::vector<Pose> link_poses;                 // hand link frames, object frame (Hand order)
  std::vector<double> link_masses;              // kg (Hand order; [0] the fixed palm)
  VecX q;                                       // the engine's joint angles (Hand order)
};

// A workspace for many runs on one scene: the shapes are the scene's shared geometry (dynamics
// role); every run builds a fresh engine world over them, so runs are independent and
// repeatable. `scene` and the geometry must outlive the simulator. One simulator per thread:
// simulators on different threads share the read-only geometry, its engine shapes and Bullet's
// global statistics counters, nothing else.
class GraspSimulator {
 public:
  // `options`: the run's; the check reads options.dynamics, and of the quasistatic section
  // tendon_force (the actuation), contact_tolerance (the placement) and unbalanced_threshold
  // (the virtual support's force bound).
  GraspSimulator(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry, const RunOptions& options);
  // Builds the scene's geometry for this simulator alone.
  GraspSimulator(const Scene& scene, const RunOptions& options);
  ~GraspSimulator();
  GraspSimulator(const GraspSimulator&) = delete;
  GraspSimulator& operator=(const GraspSimulator&) = delete;

  // The dynamic stage of one candidate, the one every caller uses (the simulate pipeline, the
  // Python module): the protocol from a placement (palm pose and starting joint angles) with
  // `actuation`, on options.dynamics.engine (both: each engine, then the combined verdict);
  // kNoContact, without a run, for a placement that touches nothing.
  DynamicResult Simulate(const Placement& placement, const Actuation& actuation);
  // Simulate, keeping the state of the run along world -z (each engine's, with engine both) at
  // `sample_hz` in DynamicResult::samples, for replaying it; the verdict and figures are Simulate's.
  DynamicResult Record(const Placement& placement, const Actuation& actuation, double sample_hz);
  // The same on one engine (kBullet or kMujoco), whatever the options say.
  DynamicResult SimulateWith(DynamicsEngine engine, const Placement& placement, const Actuation& actuation);
  // The same from the palm pose `palm_in_object` (object frame), the hand at rest, with the
  // scene's actuation under the options (SceneActuation).
  DynamicResult Simulate(const Pose& palm_in_object);
  // Places the hand with core's Place (at quasistatic.contact_tolerance), then Simulate.
  // `collision` may be null (one is built over the simulator's geometry for the call).
  DynamicResult SimulateCandidate(const Candidate& candidate, CollisionWorld* collision);
  // Builds the world with the palm at `palm_in_object` and the joints at `q`, and reads it back
  // (the MuJoCo world when options.dynamics.engine is mujoco: link poses, q, object mass and frame).
  DynamicsWorldInfo Inspect(const Pose& palm_in_object, const VecX& q);

  const DynamicsOptions& options() const { return run_.dynamics; }

 private:
  const Scene& scene_;
  std::shared_ptr<const SceneGeometry> geometry_;
  RunOptions run_;
  const DynamicsOptions& options_;  // run_.dynamics
  struct Engine;                    // Bullet state reused by every world (collision configuration)
  std::unique_ptr<Engine> engine_;
  double sample_hz_{0.0};           // Record's rate while it runs; 0 otherwise
};

// The directions of dynamics.hold_test directions, in the hand frame (+z = the approach, from the
// palm toward the object), in the order they are tried after the hold along world -z: pulling
// the object out of the hand first, pressing it into the palm last.
struct HoldDirection {
  const char* name;  // "+approach", "+x", "-x", "+y", "-y", "-approach"
  Vec3 axis;         // unit, hand frame
};
const std::vector<HoldDirection>& HoldDirections();

// Engine both: kHeld only when both engines hold; kUncertain when one holds and the other does
// not; two different ways of not holding keep Bullet's verdict. The figures are Bullet's, the
// message names both verdicts, `engines` keeps each result (Bullet first), the time is the sum.
DynamicResult CombineEngines(const DynamicResult& bullet, const DynamicResult& mujoco);

// One-shot forms of the above (each builds the scene's geometry anew).
DynamicResult SimulateGrasp(const Scene& scene, const RunOptions& options, const Pose& palm_in_object);
DynamicResult SimulateCandidate(const Scene& scene, const RunOptions& options, const Candidate& candidate,
                                CollisionWorld* collision);

}  // namespace graspsim
