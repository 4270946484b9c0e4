// The dynamic check's options and result (docs/design.md section 7): what the scene does not
// say (verdict thresholds, modelling details), and what a run gives. The shapes' collision
// margin and contact clipping belong to the scene's geometry (core/geometry.h).
#pragma once

#include <string>
#include <vector>

#include "core/types.h"

namespace graspsim {

// What the scene does not say: verdict thresholds and modelling details (SI units).
struct DynamicsOptions {
  double gravity{kStandardGravity};  // m/s^2, along world -z (hold; closing too on a table)
  double held_displacement{0.02};    // m, com motion relative to the palm over the hold
  double held_rotation_deg{20.0};    // deg, rotation relative to the palm over the hold
  int held_min_links{2};             // hand links (palm included) touching at the end
  double eject_displacement{0.05};   // m, com motion relative to the palm while closing
  double drop_displacement{0.05};    // m, the hold stops early once the object moved this far
  double max_penetration{0.01};      // m, deeper hand-object penetration is a kSimError
  double slip_window{0.5};           // s, slip speed measured over the last slip_window
  double contact_distance{0.001};    // m, a link touches the object at a contact this close
  double support_travel{0.002};      // m, offset at which the virtual support saturates
  double table_friction{0.5};        // table-object Coulomb friction (kTable)
  double solver_residual{0.0};       // Bullet's least-squares residual to stop iterating early
                                     // (squared impulse, (N s)^2); 0: always solver_iterations
  // Bullet only (docs/design.md section 7, "The collision side"). m, a hand-object or
  // table-object contact point farther apart than this is kept in its manifold (and counts for
  // touching) but gives the solver no rows; infinity (Bullet's default): every point of the
  // manifold, out to the contact breaking threshold.
  double contact_processing_threshold{1e-4};
  // Bullet only: box-hull pairs that a separating axis proves farther apart than Bullet would
  // report a contact skip its GJK for the step; the contacts, and so the run, are the same.
  bool separation_pretest{true};
  bool early_exit{true};             // stop once ejected or dropped
  // Early end of a settled hold (scene key dynamics.early_end; docs/design.md section 7).
  double settle_window{0.1};         // s, window over which the object must rest
  double settle_speed{0.001};        // m/s, com speed relative to the palm in each half-window
  double settle_speed_change{0.0005};// m/s, change of that speed between the halves
  double settle_angular_speed{0.0175};   // rad/s (1 deg/s), the same for the rotation
  double settle_angular_change{0.00873}; // rad/s (0.5 deg/s)
  double settle_margin{0.5};         // extrapolated motion must stay below this share of the held limits
  double settle_outside{1.2};        // ... or the motion less its extrapolation above this multiple of them
  // Early end of a settled closing (scene key dynamics.early_end_closing; docs/design.md section 7):
  // over the last settle_window with the tendon at its full force, the object rests as in the hold
  // (settle_speed, settle_angular_speed and their changes), every joint turns slower than
  // close_joint_speed over each half-window and the set of touching links does not change.
  double close_joint_speed{0.1};     // rad/s (5.7 deg/s), every joint's mean rate over each half-window

  bool IsValid(std::string* error) const;
};

struct DynamicResult {
  // kUncertain: dynamics.engine both, and the engines disagree on whether the object is held.
  enum class Verdict { kHeld, kDropped, kEjected, kSimError, kNoContact, kUncertain };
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
  int close_steps{0};            // of which closing (fewer than close_time / timestep once it settled)
  double wall_seconds{0.0};      // world construction and stepping
  double cpu_seconds{0.0};       // the same in this thread's CPU time
  Pose final_object_in_palm{Pose::Identity()};  // object frame in the palm frame, at the end
  VecX final_q;                  // joint angles at the end (rad)
  std::string hold_direction;    // hold_test directions: the hand axis whose hold failed ("" if none)
  std::string engine;            // "bullet", "mujoco", or "both" (then `engines` holds each run)
  std::vector<DynamicResult> engines;  // engine both: each engine's own result, Bullet first
};

const char* VerdictName(DynamicResult::Verdict verdict);  // "held", "dropped", ...

}  // namespace graspsim
