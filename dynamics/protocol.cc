#include "dynamics/protocol.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "core/scene.h"
#include "dynamics/virtual_support.h"

namespace graspsim::internal {
namespace {

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

// The virtual support at the object body's start pose (docs/design.md section 7).
VirtualSupport SupportAtStart(const SceneGeometry& geometry, const BodyState& body,
                              const DynamicsOptions& options, double support_force, double dt) {
  const Scene& scene = geometry.scene();
  return MakeVirtualSupport(body.com, body.rotation, scene.object.mass_properties.mass,
                            geometry.object_frame().moments, support_force,
                            scene.object.rho, options.support_travel, dt);
}

void ApplySupport(const VirtualSupport& support, EngineWorld* world) {
  const BodyState b = world->ObjectBody();
  Vec3 force, torque;
  support.Wrench(b.com, b.velocity, b.rotation, b.angular_velocity, &force, &torque);
  world->ApplyObjectWrench(force, torque);
}

}  // namespace

HoldTrajectory RunProtocol(EngineWorld* w, const SceneGeometry& geometry, const DynamicsOptions& opt,
                           const Actuation& actuation, bool table, const Vec3& hold_gravity, double support_force,
                           int record_every) {
  const Scene& scene = geometry.scene();
  const DynamicsOptions& dp = opt;
  const int n = scene.hand.NumJoints();
  const double dt = dp.timestep;
  const double tendon = actuation.RampEnd();  // every tendon at its maximum
  const Pose palm_inv = w->palm_in_world().inverse();

  VirtualSupport support;
  if (table) w->SetGravity(opt.gravity);
  else support = SupportAtStart(geometry, w->ObjectBody(), opt, support_force, dt);

  HoldTrajectory run;
  run.dt = dt;
  run.close_steps = std::max(0, static_cast<int>(std::lround(dp.close_time / dt)));
  const int hold_steps = std::max(0, static_cast<int>(std::lround(dp.hold_time / dt)));
  run.hold_steps = hold_steps;
  run.early_end = dp.early_end;
  run.early_end_closing = dp.early_end_closing;
  // The ramp ends at ramp_time, at the latest with the closing.
  const double ramp_time = std::min(dp.ramp_time, dp.close_time);
  run.ramp_steps = std::min(run.close_steps, static_cast<int>(std::ceil(ramp_time / dt - 1e-9)));
  run.com.reserve(run.close_steps + hold_steps + 1);
  run.rotation.reserve(run.close_steps + hold_steps + 1);
  run.links.reserve(run.close_steps + hold_steps + 1);
  // The closing can end early only after the ramp (ClosingSettled): with the ramp filling the
  // whole closing, as by default, its per-step record is not kept at all.
  const bool closing_can_end = run.early_end_closing && run.ramp_steps < run.close_steps;
  if (closing_can_end) {
    run.link_set.reserve(run.close_steps + 1);
    run.joint_q.reserve(run.close_steps + 1);
  }
  auto com_in_palm = [&]() { return Vec3(palm_inv * w->ObjectBody().com); };
  auto object_in_palm = [&]() { return Pose(palm_inv * w->ObjectWorld()); };

  std::vector<char> touching;
  run.com0 = com_in_palm();
  run.hold_start_pose = object_in_palm();
  run.hold_start_com = run.com0;
  VecX q(n), qd(n);
  auto record = [&](int steps_taken, bool hold) {
    DynamicSample s;
    s.time = steps_taken * dt;
    s.hold = hold;
    s.object_in_palm = object_in_palm();
    VecX rate(n);
    w->JointState(&s.q, &rate);
    run.samples.push_back(std::move(s));
  };
  if (record_every > 0) record(0, false);

  // run.close_steps drops to the steps taken when the closing settles early.
  for (int step = 0; step < run.close_steps + hold_steps; ++step) {
    const bool closing = step < run.close_steps;
    if (step == run.close_steps) {
      // Hold: support off, gravity on.
      w->RemoveTable();
      w->SetGravityVector(hold_gravity);
      run.hold_start_pose = object_in_palm();
      run.hold_start_com = com_in_palm();
      run.hold_start_step = step;
    }
    const double t = step * dt;
    const double alpha = ramp_time > 0.0 ? tendon * Clamp(t / ramp_time, 0.0, 1.0) : tendon;
    w->JointState(&q, &qd);
    // R alpha - k (q - theta0), tendon t pulling min(alpha, max_t) of the common ramp.
    w->SetJointTorques(ActuationTorque(actuation, alpha, q), actuation.damping);
    if (closing && !table) ApplySupport(support, w);

    const bool finite = w->Step();
    run.steps = step + 1;
    if (!finite) {
      run.sim_error = w->StepError();
      break;
    }
    const double pen = w->ScanContacts(opt.contact_distance, &touching);
    run.max_penetration = std::max(run.max_penetration, pen);
    if (pen > opt.max_penetration) {
      std::ostringstream msg;
      msg << "penetration " << pen * 1e3 << " mm at t = " << (step + 1) * dt << " s";
      run.sim_error = msg.str();
      break;
    }
    const Pose in_palm = object_in_palm();
    run.com.push_back(com_in_palm());
    run.rotation.emplace_back(in_palm.linear());
    run.links.push_back(static_cast<int>(std::count_if(touching.begin(), touching.end(), [](char c) { return c != 0; })));
    if (record_every > 0 && run.steps % record_every == 0) record(run.steps, !closing);
    if (opt.early_exit && HoldShouldStop(run, opt)) break;
    if (closing && closing_can_end) {
      std::uint64_t set = 0;
      for (size_t l = 0; l < touching.size(); ++l)
        if (touching[l]) set |= std::uint64_t{1} << std::min<size_t>(l, 63);
      w->JointState(&q, &qd);
      run.link_set.push_back(set);
      run.joint_q.push_back(q);
      if (ClosingSettled(run, opt)) run.close_steps = step + 1;  // the hold starts with the next step
    }
  }
  if (record_every > 0 && run.steps % record_every != 0 && run.sim_error.empty())
    record(run.steps, run.steps > run.close_steps);
  VecX qd_end;
  w->JointState(&run.final_q, &qd_end);
  run.final_object_in_palm = object_in_palm();
  w->ScanContacts(opt.contact_distance, &touching);
  for (size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) run.touching_links.push_back(static_cast<int>(l));
  return run;
}

}  // namespace graspsim::internal
