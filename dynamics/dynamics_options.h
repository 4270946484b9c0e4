// The dynamic check's result (docs/design.md section 7): what a run gives. Its options,
// DynamicsOptions, are the run options' (core/run_options.h): the scene file's dynamics keys and
// what no file says (verdict thresholds, modelling details), the Bullet shapes' collision margin
// and contact clipping among them (dynamics/bullet/bullet_shapes.h).
#pragma once

#include <string>
#include <vector>

#include "core/run_options.h"
#include "core/types.h"

namespace graspsim {

// The state of a dynamic run at one time, kept only when asked for (GraspSimulator::Record): the
// dynamic check replayed (report/grasp_gltf.h's animation).
struct DynamicSample {
  double time{0.0};                       // s since the closing began
  Pose object_in_palm{Pose::Identity()};  // the object frame in the palm frame
  VecX q;                                 // joint angles (rad)
  bool hold{false};                       // taken in the hold (support off, gravity on), not the closing
};

struct DynamicResult {
  // kUncertain: dynamics.engine both, and the engines disagree on whether the object is held.
  // kNoContact and kPenetrates are given without a run (a placement that touches nothing, a given
  // pose inside the object).
  enum class Verdict { kHeld, kDropped, kEjected, kSimError, kNoContact, kUncertain, kPenetrates };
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
  std::vector<DynamicSample> samples;  // GraspSimulator::Record only: the run at its sample times
};

const char* VerdictName(DynamicResult::Verdict verdict);  // "held", "dropped", ...

}  // namespace graspsim
