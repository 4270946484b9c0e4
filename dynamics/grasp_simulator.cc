// The protocol of the dynamic check (see dynamic_grasp.h): closing with the virtual support or
// the table, then the hold; the run is recorded and judged by dynamics/hold_verdict.h.
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/bullet_world.h"
#include "dynamics/dynamic_grasp.h"
#include "dynamics/hold_verdict.h"
#include "dynamics/virtual_support.h"

namespace graspsim {
namespace {

using internal::BulletWorld;
using internal::FromBt;
using internal::ToBt;

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

bool AllFinite(const btTransform& t) {
  const btVector3& o = t.getOrigin();
  const btMatrix3x3& b = t.getBasis();
  bool ok = std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z());
  for (int i = 0; i < 3; ++i) ok = ok && std::isfinite(b[i].x()) && std::isfinite(b[i].y()) && std::isfinite(b[i].z());
  return ok;
}

// The virtual support at the object body's start pose (docs/design.md section 7).
VirtualSupport SupportAtStart(const SceneGeometry& geometry, const btRigidBody& body,
                              const DynamicsOptions& options, double dt) {
  const Scene& scene = geometry.scene();
  const btTransform t = body.getCenterOfMassTransform();
  return MakeVirtualSupport(FromBt(t.getOrigin()), FromBt(t).linear(), scene.object.mass_properties.mass,
                            geometry.object_body().frame.moments, scene.quasistatic.unbalanced_threshold,
                            scene.object.rho, options.support_travel, dt);
}

void ApplySupport(const VirtualSupport& support, btRigidBody* body) {
  const btTransform t = body->getCenterOfMassTransform();
  Vec3 force, torque;
  support.Wrench(FromBt(t.getOrigin()), FromBt(body->getLinearVelocity()), FromBt(t).linear(),
                 FromBt(body->getAngularVelocity()), &force, &torque);
  body->applyCentralForce(ToBt(force));
  body->applyTorque(ToBt(torque));
}

}  // namespace

struct GraspSimulator::Engine {
  btDefaultCollisionConfiguration collision_config;  // reused by every world of the simulator
};

GraspSimulator::GraspSimulator(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry,
                               const DynamicsOptions& options)
    : scene_(scene), geometry_(std::move(geometry)), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!(scene.dynamics.timestep > 0.0)) throw std::invalid_argument("SimulateGrasp: dynamics.timestep must be > 0");
  if (!geometry_ || &geometry_->scene() != &scene)
    throw std::invalid_argument("GraspSimulator: the geometry was not built for this scene");
  engine_ = std::make_unique<Engine>();
}

GraspSimulator::GraspSimulator(const Scene& scene, const DynamicsOptions& options)
    : GraspSimulator(scene, BuildSceneGeometry(scene), options) {}

GraspSimulator::~GraspSimulator() = default;

DynamicsWorldInfo GraspSimulator::Inspect(const Pose& palm_in_object, const VecX& q) {
  BulletWorld bw(*geometry_, options_, &engine_->collision_config, palm_in_object, q, /*with_table=*/false);
  DynamicsWorldInfo info;
  const btRigidBody& body = bw.object();
  info.object_mass = body.getMass();
  const btVector3 inv = body.getInvInertiaDiagLocal();
  info.object_inertia = Vec3(1.0 / inv.x(), 1.0 / inv.y(), 1.0 / inv.z());
  info.object_body_in_object = scene_.object.pose.inverse() * FromBt(body.getCenterOfMassTransform());
  const Pose world_to_object = scene_.object.pose.inverse();
  for (const Pose& p : bw.LinkPosesWorld()) info.link_poses.push_back(world_to_object * p);
  const int n = scene_.hand.NumJoints();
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

DynamicResult GraspSimulator::Simulate(const Placement& placement, const Actuation& actuation) {
  const auto wall_start = std::chrono::steady_clock::now();
  const DynamicsParams& dp = scene_.dynamics;
  const DynamicsOptions& opt = options_;
  const int n = scene_.hand.NumJoints();
  const double dt = dp.timestep;
  const double tendon = actuation.tendon_force;
  const bool table = dp.support == Support::kTable;

  BulletWorld bw(*geometry_, opt, &engine_->collision_config, placement.palm, placement.q, table);
  btRigidBody& body = bw.object();
  btMultiBody& mb = bw.hand();
  const Pose palm_inv = bw.palm_world().inverse();

  VirtualSupport support;
  if (table) bw.SetGravity(opt.gravity);
  else support = SupportAtStart(*geometry_, body, opt, dt);

  HoldTrajectory run;
  run.dt = dt;
  run.close_steps = std::max(0, static_cast<int>(std::lround(dp.close_time / dt)));
  const int hold_steps = std::max(0, static_cast<int>(std::lround(dp.hold_time / dt)));
  run.com.reserve(run.close_steps + hold_steps + 1);
  auto com_in_palm = [&]() { return Vec3(palm_inv * FromBt(body.getCenterOfMassPosition())); };
  auto object_in_palm = [&]() { return Pose(palm_inv * bw.ObjectWorld()); };

  std::vector<char> touching;
  run.com0 = com_in_palm();
  run.hold_start_pose = object_in_palm();
  run.hold_start_com = run.com0;
  VecX q(n), qd(n);

  const int total_steps = run.close_steps + hold_steps;
  for (int step = 0; step < total_steps; ++step) {
    const bool closing = step < run.close_steps;
    if (step == run.close_steps) {
      // Hold: support off, gravity on.
      bw.RemoveTable();
      bw.SetGravity(opt.gravity);
      run.hold_start_pose = object_in_palm();
      run.hold_start_com = com_in_palm();
      run.hold_start_step = step;
    }
    const double t = step * dt;
    const double alpha = dp.close_time > 0.0 ? tendon * Clamp(t / dp.close_time, 0.0, 1.0) : tendon;
    for (int j = 0; j < n; ++j) {
      q[j] = mb.getJointPos(j);
      qd[j] = mb.getJointVel(j);
    }
    const VecX tau = ActuationTorque(actuation, alpha, q);  // r alpha - k (q - theta0)
    for (int j = 0; j < n; ++j) mb.addJointTorque(j, tau[j] - actuation.damping[j] * qd[j]);
    if (closing && !table) ApplySupport(support, &body);

    bw.world().stepSimulation(dt, 0, dt);
    run.steps = step + 1;

    if (!AllFinite(body.getCenterOfMassTransform())) {
      run.sim_error = "non-finite object state";
      break;
    }
    const double pen = bw.ScanContacts(opt.contact_distance, &touching);
    run.max_penetration = std::max(run.max_penetration, pen);
    if (pen > opt.max_penetration) {
      std::ostringstream msg;
      msg << "penetration " << pen * 1e3 << " mm at t = " << (step + 1) * dt << " s";
      run.sim_error = msg.str();
      break;
    }
    run.com.push_back(com_in_palm());
    if (opt.early_exit && HoldShouldStop(run, opt)) break;
  }
  run.final_q.resize(n);
  for (int j = 0; j < n; ++j) run.final_q[j] = mb.getJointPos(j);
  run.final_object_in_palm = object_in_palm();
  bw.ScanContacts(opt.contact_distance, &touching);
  for (size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) run.touching_links.push_back(static_cast<int>(l));

  DynamicResult result = JudgeHold(run, opt);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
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
