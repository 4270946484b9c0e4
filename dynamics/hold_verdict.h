// The verdict of the dynamic check as a pure function of the recorded run (docs/design.md
// section 7): no physics engine involved, so every rule can be tested on a hand-made trajectory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/types.h"
#include "dynamics/dynamics_options.h"

namespace graspsim {

// What a run of the protocol records: the object's com in the palm frame after every step.
struct HoldTrajectory {
  double dt{0.001};                 // s, time step
  int close_steps{0};               // steps of the closing phase; the hold follows (set to the steps
                                    // taken when the closing ended early)
  int ramp_steps{0};                // the tendon force is full from this step on
  int steps{0};                     // steps taken (a step that failed counts, with no sample)
  Vec3 com0{Vec3::Zero()};          // com in the palm frame before the first step (m)
  std::vector<Vec3> com;            // com in the palm frame after each step (m)
  std::vector<Eigen::Quaterniond> rotation;  // object orientation in the palm frame after each step
                                             // (may be empty: then no settling is judged)
  std::vector<int> links;           // hand links touching after each step (with `rotation`)
  std::vector<std::uint64_t> link_set;  // which: bit l for link l (links from 63 on share bit 63);
                                        // with joint_q, may be empty: then the closing runs in full
  std::vector<VecX> joint_q;        // joint angles after each closing step (rad)
  int hold_steps{0};                // steps the hold takes in full
  bool early_end{false};            // end the hold once settled (dynamics.early_end)
  bool early_end_closing{false};    // end the closing once settled (dynamics.early_end_closing)
  Vec3 hold_start_com{Vec3::Zero()};          // com when the hold began (com0 if it never did)
  Pose hold_start_pose{Pose::Identity()};     // object in the palm frame when the hold began
  int hold_start_step{0};                     // the step at which the hold began (0 if never)
  double max_penetration{0.0};      // m, deepest hand-object contact over the run
  std::string sim_error;            // non-empty: the engine failed (non-finite state, deep penetration)
  Pose final_object_in_palm{Pose::Identity()};
  VecX final_q;                     // joint angles at the end (rad)
  std::vector<int> touching_links;  // hand links touching at the end, ascending
  std::vector<DynamicSample> samples;  // with RunProtocol's record_every: the start, every that many steps, the end
};

// Whether the hold has settled at its last sample (docs/design.md section 7, "Early end"):
// kHeld when the object rests relative to the palm (over the last settle_window the com speed
// and angular speed of each half-window are below settle_speed and settle_angular_speed, and
// change by less than settle_speed_change and settle_angular_change between the halves), at
// least held_min_links links touched at every step of the window, and the displacement and
// rotation so far plus the current rate times the hold's remaining time stay within
// settle_margin of the held limits; kOutside when it rests and the displacement or rotation
// less that extrapolation exceeds settle_outside times the held limit; kNo otherwise, and
// always without `early_end`, before a full window of the hold, or at the hold's last step.
// `creep` (optional) receives the com speed extrapolated (m/s) when the window was judged.
enum class Settled { kNo, kHeld, kOutside };
Settled HoldSettled(const HoldTrajectory& trajectory, const DynamicsOptions& options, double* creep = nullptr);

// Whether the closing can end at its last sample (docs/design.md section 7, "Early end of the
// closing"): with `early_end_closing`, a sample before the closing's last, and the tendon at its
// full force over the whole last settle_window (its first sample at ramp_steps - 1 or later):
// every joint's angle changed by less than close_joint_speed times the half-window's duration
// over each half of the window (a rate from the angles, blind to a joint's jitter at a stop), the set of
// touching links was the same at every step of it, the object rested relative to the palm as
// HoldSettled asks (each half-window's com and angular speed below settle_speed and
// settle_angular_speed, changing by less than settle_speed_change and settle_angular_change), and
// its displacement since the start plus that speed over the rest of the closing stays below
// settle_margin times eject_displacement.
bool ClosingSettled(const HoldTrajectory& trajectory, const DynamicsOptions& options);

// True when the last sample ends the run early: pushed beyond eject_displacement while closing,
// moved beyond drop_displacement since the hold began, or (early_end) the hold has settled.
bool HoldShouldStop(const HoldTrajectory& trajectory, const DynamicsOptions& options);

// The verdict and figures of a run (every DynamicResult field but wall_seconds): kSimError when
// the engine failed or a joint angle is not finite; kEjected when the com moved more than
// eject_displacement relative to the palm while closing; kHeld when over the hold it moved less
// than held_displacement and held_rotation_deg and touches held_min_links links or more;
// kDropped otherwise. The slip speed of a hold that ended settled is the settled creep rate.
DynamicResult JudgeHold(const HoldTrajectory& trajectory, const DynamicsOptions& options);

}  // namespace graspsim
