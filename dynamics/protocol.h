// The protocol of the dynamic check on one engine's world (internal to dynamics; docs/design.md
// section 7): the closing with the virtual support or the table, then the hold with gravity on,
// recorded step by step as a HoldTrajectory for JudgeHold (hold_verdict.h). Every engine of the
// product (grasp_simulator.cc) and the DART measurement (bench/bench_dart.cpp) run this one.
#pragma once

#include "core/actuation.h"
#include "core/geometry.h"
#include "dynamics/dynamics_options.h"
#include "dynamics/engine_world.h"
#include "dynamics/hold_verdict.h"

namespace graspsim::internal {

// Closing, then the hold with gravity `hold_gravity` (world, m/s^2); `table` closes on the table
// with gravity on instead of the virtual support, whose force is clamped to `support_force` (N;
// quasistatic.unbalanced_threshold) and its torque to support_force * rho. `record_every` > 0
// keeps the state before the first step, after every that many steps and at the end in `samples`
// (reading the state only: the run is the same).
HoldTrajectory RunProtocol(EngineWorld* w, const SceneGeometry& geometry, const DynamicsOptions& opt,
                           const Actuation& actuation, bool table, const Vec3& hold_gravity, double support_force,
                           int record_every = 0);

}  // namespace graspsim::internal
