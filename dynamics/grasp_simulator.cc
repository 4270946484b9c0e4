// The protocol of the dynamic check (see dynamic_grasp.h): closing with the virtual support or
// the table, then the hold, the same for every engine (dynamics/engine_world.h); the run is
// recorded and judged by dynamics/hold_verdict.h.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "core/scene_params.h"
#include "dynamics/bullet_world.h"
#include "dynamics/dynamic_grasp.h"
#include "dynamics/hold_verdict.h"
#include "dynamics/mujoco_world.h"
#include "dynamics/virtual_support.h"

namespace graspsim {
namespace {

using internal::BodyState;
using internal::BulletWorld;
using internal::EngineWorld;
using internal::FromBt;
using internal::MujocoWorld;
using internal::ToBt;

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

// CPU time of the calling thread (s).
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// The virtual support at the object body's start pose (docs/design.md section 7).
VirtualSupport SupportAtStart(const SceneGeometry& geometry, const BodyState& body,
                              const DynamicsOptions& options, double dt) {
  const Scene& scene = geometry.scene();
  return MakeVirtualSupport(body.com, body.rotation, scene.object.mass_properties.mass,
                            geometry.object_body().frame.moments, scene.quasistatic.unbalanced_threshold,
                            scene.object.rho, options.support_travel, dt);
}

void ApplySupport(const VirtualSupport& support, EngineWorld* world) {
  const BodyState b = world->ObjectBody();
  Vec3 force, torque;
  support.Wrench(b.com, b.velocity, b.rotation, b.angular_velocity, &force, &torque);
  world->ApplyObjectWrench(force, torque);
}

// The protocol on one engine's world: closing, then the hold with gravity `hold_gravity` (world,
// m/s^2), recorded step by step.
HoldTrajectory RunProtocol(EngineWorld* w, const SceneGeometry& geometry, const DynamicsOptions& opt,
                           const Actuation& actuation, bool table, const Vec3& hold_gravity) {
  const Scene& scene = geometry.scene();
  const DynamicsParams& dp = scene.dynamics;
  const int n = scene.hand.NumJoints();
  const double dt = dp.timestep;
  const double tendon = actuation.RampEnd();  // every tendon at its maximum
  const Pose palm_inv = w->palm_world().inverse();

  VirtualSupport support;
  if (table) w->SetGravity(opt.gravity);
  else support = SupportAtStart(geometry, w->ObjectBody(), opt, dt);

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
  VecX qd_end;
  w->JointState(&run.final_q, &qd_end);
  run.final_object_in_palm = object_in_palm();
  w->ScanContacts(opt.contact_distance, &touching);
  for (size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) run.touching_links.push_back(static_cast<int>(l));
  return run;
}

}  // namespace

const std::vector<HoldDirection>& HoldDirections() {
  static const std::vector<HoldDirection> directions = {
      {"+approach", Vec3(0, 0, 1)}, {"+x", Vec3(1, 0, 0)}, {"-x", Vec3(-1, 0, 0)},
      {"+y", Vec3(0, 1, 0)},        {"-y", Vec3(0, -1, 0)}, {"-approach", Vec3(0, 0, -1)}};
  return directions;
}

DynamicResult CombineEngines(const DynamicResult& bullet, const DynamicResult& mujoco) {
  using Verdict = DynamicResult::Verdict;
  DynamicResult r = bullet;
  const bool bh = bullet.verdict == Verdict::kHeld, mh = mujoco.verdict == Verdict::kHeld;
  r.verdict = bh != mh ? Verdict::kUncertain : bullet.verdict;
  r.message = std::string("bullet ") + VerdictName(bullet.verdict) + ": " + bullet.message + "; mujoco " +
              VerdictName(mujoco.verdict) + ": " + mujoco.message;
  r.engine = "both";
  r.wall_seconds = bullet.wall_seconds + mujoco.wall_seconds;
  r.cpu_seconds = bullet.cpu_seconds + mujoco.cpu_seconds;
  r.engines = {bullet, mujoco};
  return r;
}

struct GraspSimulator::Engine {
  Engine(const SceneGeometry& geometry, const DynamicsOptions& options) : worlds(geometry, options) {}
  internal::WorldFactory worlds;
};

GraspSimulator::GraspSimulator(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry,
                               const DynamicsOptions& options)
    : scene_(scene), geometry_(std::move(geometry)), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!(scene.dynamics.timestep > 0.0)) throw std::invalid_argument("SimulateGrasp: dynamics.timestep must be > 0");
  if (!geometry_ || &geometry_->scene() != &scene)
    throw std::invalid_argument("GraspSimulator: the geometry was not built for this scene");
  engine_ = std::make_unique<Engine>(*geometry_, options_);
  if (scene.dynamics.engine != DynamicsEngine::kBullet) engine_->worlds.PrepareMujoco();
}

GraspSimulator::GraspSimulator(const Scene& scene, const DynamicsOptions& options)
    : GraspSimulator(scene, BuildSceneGeometry(scene), options) {}

GraspSimulator::~GraspSimulator() = default;

DynamicsWorldInfo GraspSimulator::Inspect(const Pose& palm_in_object, const VecX& q) {
  DynamicsWorldInfo info;
  const Pose world_to_object = scene_.object.pose.inverse();
  const int n = scene_.hand.NumJoints();
  if (scene_.dynamics.engine == DynamicsEngine::kMujoco) {
    const std::unique_ptr<EngineWorld> world =
        engine_->worlds.Make(DynamicsEngine::kMujoco, palm_in_object, q, /*with_table=*/false);
    const MujocoWorld& mw = dynamic_cast<const MujocoWorld&>(*world);
    info.object_mass = mw.object_mass();
    const BodyState b = mw.ObjectBody();
    info.object_body_in_object.translation() = world_to_object * b.com;
    info.object_body_in_object.linear() = world_to_object.linear() * b.rotation;
    info.object_inertia = geometry_->object_body().frame.moments;
    for (const Pose& p : mw.LinkPosesWorld()) info.link_poses.push_back(world_to_object * p);
    VecX qd;
    mw.JointState(&info.q, &qd);
    return info;
  }
  const std::unique_ptr<EngineWorld> world =
      engine_->worlds.Make(DynamicsEngine::kBullet, palm_in_object, q, /*with_table=*/false);
  BulletWorld& bw = dynamic_cast<BulletWorld&>(*world);
  const btRigidBody& body = bw.object();
  info.object_mass = body.getMass();
  const btVector3 inv = body.getInvInertiaDiagLocal();
  info.object_inertia = Vec3(1.0 / inv.x(), 1.0 / inv.y(), 1.0 / inv.z());
  info.object_body_in_object = scene_.object.pose.inverse() * FromBt(body.getCenterOfMassTransform());
  for (const Pose& p : bw.LinkPosesWorld()) info.link_poses.push_back(world_to_object * p);
  info.link_masses.assign(scene_.hand.links.size(), 0.0);
  info.link_masses[0] = bw.hand().getBaseMass();
  info.q.resize(n);
  for (int j = 0; j < n; ++j) {
    info.q[j] = bw.hand().getJointPos(j);
    info.link_masses[scene_.hand.joints[j].child_link] = bw.hand().getLinkMass(j);
  }
  return info;
}

DynamicResult GraspSimulator::Simulate(const Pose& palm_in_object) {
  return Simulate(PlacementAt(scene_, palm_in_object), SceneActuation(scene_));
}

DynamicResult GraspSimulator::SimulateWith(DynamicsEngine engine, const Placement& placement,
                                           const Actuation& actuation) {
  // One run: a fresh world, the closing, the hold with gravity `g` along `direction` (in the
  // hand frame; `in_hand` false: along world -z).
  auto run = [&](const Vec3& direction, bool in_hand) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = ThreadCpuSeconds();
    const bool table = scene_.dynamics.support == Support::kTable;
    const std::unique_ptr<EngineWorld> world = engine_->worlds.Make(engine, placement.palm, placement.q, table);
    const Vec3 g = options_.gravity * (in_hand ? Vec3(world->palm_world().linear() * direction) : direction);
    DynamicResult result = JudgeHold(RunProtocol(world.get(), *geometry_, options_, actuation, table, g), options_);
    result.engine = DynamicsEngineName(engine);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.cpu_seconds = ThreadCpuSeconds() - cpu_start;
    return result;
  };
  DynamicResult result = run(Vec3(0.0, 0.0, -1.0), false);
  if (scene_.dynamics.hold_test != HoldTest::kDirections || result.verdict != DynamicResult::Verdict::kHeld)
    return result;

  // hold_test directions (docs/design.md section 7): the same closing (runs are repeatable, so
  // each hold starts from the same state), then gravity along each hand axis; held only when
  // every hold holds. The first that does not ends the test.
  for (const HoldDirection& d : HoldDirections()) {
    DynamicResult r = run(d.axis, true);
    result.steps += r.steps;
    result.close_steps += r.close_steps;
    result.wall_seconds += r.wall_seconds;
    result.cpu_seconds += r.cpu_seconds;
    if (r.verdict != DynamicResult::Verdict::kHeld) {
      r.steps = result.steps;
      r.close_steps = result.close_steps;
      r.wall_seconds = result.wall_seconds;
      r.cpu_seconds = result.cpu_seconds;
      r.hold_direction = d.name;
      r.message = std::string("gravity along ") + d.name + ": " + r.message;
      return r;
    }
    result.displacement = std::max(result.displacement, r.displacement);
    result.rotation_deg = std::max(result.rotation_deg, r.rotation_deg);
    result.slip_speed = std::max(result.slip_speed, r.slip_speed);
    result.max_penetration = std::max(result.max_penetration, r.max_penetration);
  }
  result.message += "; held along every hand axis too";
  return result;
}

DynamicResult GraspSimulator::Simulate(const Placement& placement, const Actuation& actuation) {
  const DynamicsEngine engine = scene_.dynamics.engine;
  if (engine != DynamicsEngine::kBoth) return SimulateWith(engine, placement, actuation);
  return CombineEngines(SimulateWith(DynamicsEngine::kBullet, placement, actuation),
                        SimulateWith(DynamicsEngine::kMujoco, placement, actuation));
}

DynamicResult GraspSimulator::SimulateCandidate(const Candidate& candidate, CollisionWorld* collision) {
  std::unique_ptr<CollisionWorld> own;
  if (!collision) {
    own = std::make_unique<CollisionWorld>(scene_, geometry_);
    collision = own.get();
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const Placement placement = Place(scene_, candidate, collision);
  if (!placement.contact) {
    DynamicResult result;
    result.verdict = DynamicResult::Verdict::kNoContact;
    result.message = "the hand touches nothing along the approach";
    result.final_q = placement.q;
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }
  return Simulate(placement, SceneActuation(scene_));
}

}  // namespace graspsim
