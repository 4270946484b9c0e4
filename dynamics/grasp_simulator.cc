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

#include "dynamics/bullet/bullet_math.h"
#include "dynamics/bullet/bullet_world.h"
#include "dynamics/dynamic_grasp.h"
#include "dynamics/hold_verdict.h"
#include "dynamics/mujoco/mujoco_world.h"
#include "dynamics/protocol.h"
#include "dynamics/virtual_support.h"

namespace graspsim {
namespace {

using internal::BodyState;
using internal::BulletWorld;
using internal::EngineWorld;
using internal::bt::FromBt;
using internal::MujocoWorld;
using internal::RunProtocol;


// CPU time of the calling thread (s).
double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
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
                               const RunOptions& options)
    : scene_(scene), geometry_(std::move(geometry)), run_(options), options_(run_.dynamics) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  if (!geometry_ || &geometry_->scene() != &scene)
    throw std::invalid_argument("GraspSimulator: the geometry was not built for this scene");
  engine_ = std::make_unique<Engine>(*geometry_, options_);
  if (options_.engine != DynamicsEngine::kBullet) engine_->worlds.PrepareMujoco();
}

GraspSimulator::GraspSimulator(const Scene& scene, const RunOptions& options)
    : GraspSimulator(scene, BuildSceneGeometry(scene), options) {}

GraspSimulator::~GraspSimulator() = default;

DynamicsWorldInfo GraspSimulator::Inspect(const Pose& palm_in_object, const VecX& q) {
  DynamicsWorldInfo info;
  const Pose world_to_object = scene_.object.pose.inverse();
  const int n = scene_.hand.NumJoints();
  if (options_.engine == DynamicsEngine::kMujoco) {
    const std::unique_ptr<EngineWorld> world =
        engine_->worlds.Make(DynamicsEngine::kMujoco, palm_in_object, q, /*with_table=*/false);
    const MujocoWorld& mw = dynamic_cast<const MujocoWorld&>(*world);
    info.object_mass = mw.object_mass();
    const BodyState b = mw.ObjectBody();
    info.object_body_in_object.translation() = world_to_object * b.com;
    info.object_body_in_object.linear() = world_to_object.linear() * b.rotation;
    info.object_inertia = geometry_->object_frame().moments;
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
  return Simulate(PlacementAt(scene_, palm_in_object), SceneActuation(scene_, run_));
}

DynamicResult GraspSimulator::SimulateWith(DynamicsEngine engine, const Placement& placement,
                                           const Actuation& actuation) {
  // One run: a fresh world, the closing, the hold with gravity `g` along `direction` (in the
  // hand frame; `in_hand` false: along world -z).
  // Record: the samples of the hold along world -z (the first run) only.
  const int record_every =
      sample_hz_ > 0.0 ? std::max(1, static_cast<int>(std::lround(1.0 / (sample_hz_ * options_.timestep)))) : 0;
  auto run = [&](const Vec3& direction, bool in_hand) {
    const auto wall_start = std::chrono::steady_clock::now();
    const double cpu_start = ThreadCpuSeconds();
    const bool table = options_.support == Support::kTable;
    const std::unique_ptr<EngineWorld> world = engine_->worlds.Make(engine, placement.palm_in_object, placement.q, table);
    const Vec3 g = options_.gravity * (in_hand ? Vec3(world->palm_in_world().linear() * direction) : direction);
    HoldTrajectory trajectory = RunProtocol(world.get(), *geometry_, options_, actuation, table, g,
                                            run_.quasistatic.unbalanced_threshold, in_hand ? 0 : record_every);
    DynamicResult result = JudgeHold(trajectory, options_);
    result.samples = std::move(trajectory.samples);
    result.engine = OptionToString(engine);
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    result.cpu_seconds = ThreadCpuSeconds() - cpu_start;
    return result;
  };
  DynamicResult result = run(Vec3(0.0, 0.0, -1.0), false);
  if (options_.hold_test != HoldTest::kDirections || result.verdict != DynamicResult::Verdict::kHeld)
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
  if (!placement.contact) {
    DynamicResult result;
    result.verdict = placement.penetrates ? DynamicResult::Verdict::kPenetrates : DynamicResult::Verdict::kNoContact;
    result.message = placement.penetrates ? "the given pose puts the hand inside the object: not simulated"
                                          : "the hand touches nothing along the approach";
    result.final_q = placement.q;
    return result;
  }
  const Actuation placed = PlacedActuation(actuation, placement);
  const DynamicsEngine engine = options_.engine;
  if (engine != DynamicsEngine::kBoth) return SimulateWith(engine, placement, placed);
  return CombineEngines(SimulateWith(DynamicsEngine::kBullet, placement, placed),
                        SimulateWith(DynamicsEngine::kMujoco, placement, placed));
}

DynamicResult GraspSimulator::Record(const Placement& placement, const Actuation& actuation, double sample_hz) {
  if (!(sample_hz > 0.0)) throw std::invalid_argument("GraspSimulator::Record: the sample rate must be > 0");
  sample_hz_ = sample_hz;
  struct Reset {
    double* hz;
    ~Reset() { *hz = 0.0; }
  } reset{&sample_hz_};
  return Simulate(placement, actuation);
}

DynamicResult GraspSimulator::SimulateCandidate(const Candidate& candidate, CollisionWorld* collision) {
  std::unique_ptr<CollisionWorld> own;
  if (!collision) {
    own = std::make_unique<CollisionWorld>(scene_, geometry_);
    collision = own.get();
  }
  return Simulate(Place(scene_, candidate, run_.quasistatic.contact_tolerance, collision), SceneActuation(scene_, run_));
}

}  // namespace graspsim
