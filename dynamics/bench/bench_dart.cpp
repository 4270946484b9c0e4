// Benchmark: the analytic cases of the dynamic check (docs/design.md section 7a,
// tests/dynamics/analytic_test.cc) run in DART 6.12, so that DART's figures stand beside Bullet's
// and MuJoCo's. The hands, boxes, friction, forces and time step are those of the tests; a DART
// world is built here with DART's own API (DART types stay in this file) behind the engine-neutral
// EngineWorld, driven by the product's own closing and hold (dynamics/protocol.h) and judged by
// the same JudgeHold.
//
//   bench_dart [--quick] [--no-sdm]
// Prints the CPU per step of the pinch on Bullet and MuJoCo (through GraspSimulator), then, for
// each DART setting (collision detector, joint damping, orientation of the friction pyramid), a
// table: case, expected, DART's figure, pass/fail against the tests' tolerance. --quick: DART's
// default setting only; --no-sdm: without the SDM hand's side pinch. DART's default constraint
// solver throughout (boxed LCP, Dantzig, PGS as its fallback).
// A benchmark, not a test: it prints figures and always exits 0 unless DART throws.
#include <time.h>

#include <dart/collision/CollisionFilter.hpp>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/constraint/BoxedLcpConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/constraint/DantzigBoxedLcpSolver.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/actuation.h"
#include "core/placement.h"
#include "core/scene.h"
#include "core/scene_params.h"
#include "dynamics/dynamic_grasp.h"
#include "dynamics/engine_world.h"
#include "dynamics/hold_verdict.h"
#include "dynamics/protocol.h"
#include "tests/dynamics/pad_hand.h"

namespace graspsim {
namespace {

using internal::BodyState;
using internal::EngineWorld;
using Verdict = DynamicResult::Verdict;
namespace dd = dart::dynamics;

double ThreadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// What is varied: the collision detector, the joint damping and the friction pyramid's orientation.
enum class Collider { kFclMesh, kFclPrimitive, kDart };
struct DartSetting {
  Collider collider{Collider::kFclMesh};
  // The first friction direction in the world frame on every hand shape; zero: DART's default
  // (derived from world z). The pyramid's two edges are the tangents derived from it.
  Vec3 friction_direction{Vec3::Zero()};
  // Joint damping as DART's damping coefficient (implicit, DART's way) or as an explicit torque
  // -c qd added to the joint force (the Bullet world's way).
  bool explicit_damping{false};
  std::string name;
};

constexpr double kMinLinkMass = 1e-4;   // kg, as the other engines
constexpr double kMinInertia = 1e-10;   // kg m^2
constexpr double kTableThickness = 0.1; // m

Eigen::Isometry3d Iso(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}
Pose FromIso(const Eigen::Isometry3d& t) {
  Pose p = Pose::Identity();
  p.linear() = t.linear();
  p.translation() = t.translation();
  return p;
}

// One DART world of the protocol: the hand a skeleton welded to the world at the palm, one
// revolute joint per hand joint (link frame = joint frame), the object a free body whose frame is
// its principal frame, the table a static box under the object. Hand shapes collide with the
// object only. Friction: DART gives a pair the smaller of its two shapes' coefficients, so the
// hand carries mu, the table table_friction and the object the larger of the two (hand-object
// mu, table-object table_friction, as in the other engines).
class DartWorld : public EngineWorld {
 public:
  DartWorld(const Scene& scene, const DynamicsOptions& opt, const DartSetting& setting, const Pose& palm_in_object,
            const VecX& q, bool with_table)
      : scene_(scene), explicit_damping_(setting.explicit_damping) {
    const Hand& hand = scene.hand;
    const double mu = scene.contact.friction;
    world_ = dart::simulation::World::create("graspsim");
    world_->setTimeStep(opt.timestep);
    world_->setGravity(Eigen::Vector3d::Zero());
    auto* solver = world_->getConstraintSolver();
    switch (setting.collider) {
      case Collider::kFclMesh: {
        auto fcl = dart::collision::FCLCollisionDetector::create();
        fcl->setPrimitiveShapeType(dart::collision::FCLCollisionDetector::MESH);
        solver->setCollisionDetector(fcl);
        break;
      }
      case Collider::kFclPrimitive: {
        auto fcl = dart::collision::FCLCollisionDetector::create();
        fcl->setPrimitiveShapeType(dart::collision::FCLCollisionDetector::PRIMITIVE);
        solver->setCollisionDetector(fcl);
        break;
      }
      case Collider::kDart: solver->setCollisionDetector(dart::collision::DARTCollisionDetector::create()); break;
    }

    palm_in_world_ = scene.object.pose * palm_in_object;
    hand_ = dd::Skeleton::create("hand");
    hand_->setSelfCollisionCheck(false);
    links_.assign(hand.links.size(), nullptr);
    joints_.assign(hand.joints.size(), nullptr);
    auto root = hand_->createJointAndBodyNodePair<dd::WeldJoint>(nullptr);
    root.first->setTransformFromParentBodyNode(Iso(palm_in_world_));
    links_[0] = root.second;
    AddLink(0, mu, setting);
    for (int j = 0; j < hand.NumJoints(); ++j) joints_[j]->setPosition(0, q[j]);

    // The object: body frame = principal frame (com, principal axes).
    const MassProperties& mp = scene.object.mass_properties;
    Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
    principal_ = Pose::Identity();
    principal_.linear() = axes;
    principal_.translation() = mp.com;
    moments_ = eig.eigenvalues().cwiseMax(kMinInertia);
    object_skel_ = dd::Skeleton::create("object");
    auto obj = object_skel_->createJointAndBodyNodePair<dd::FreeJoint>(nullptr);
    object_ = obj.second;
    object_->setInertia(dd::Inertia(mp.mass, Eigen::Vector3d::Zero(), Mat3(moments_.asDiagonal())));
    double z0 = std::numeric_limits<double>::infinity();
    for (const MeshPart& part : scene.object.mesh.parts) {
      // Box parts only (the analytic cases): the part's bounding box, checked to be the part.
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const Vec3& v : part.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
        z0 = std::min(z0, (scene.object.pose * v).z());
      }
      for (const Vec3& v : part.vertices)
        for (int k = 0; k < 3; ++k)
          if (std::min(std::abs(v[k] - lo[k]), std::abs(v[k] - hi[k])) > 1e-9)
            throw std::invalid_argument("bench_dart: the object's parts must be axis-aligned boxes");
      auto sn = object_->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
          std::make_shared<dd::BoxShape>(hi - lo));
      Pose at = Pose::Identity();
      at.translation() = 0.5 * (lo + hi);
      sn->setRelativeTransform(Iso(principal_.inverse() * at));
      sn->getDynamicsAspect()->setFrictionCoeff(std::max(mu, opt.table_friction));
    }
    obj.first->setPositions(dd::FreeJoint::convertToPositions(Iso(scene.object.pose * principal_)));
    world_->addSkeleton(hand_);
    world_->addSkeleton(object_skel_);

    // The table: a static box whose top is the object's lowest vertex.
    table_skel_ = dd::Skeleton::create("table");
    auto t = table_skel_->createJointAndBodyNodePair<dd::WeldJoint>(nullptr);
    Eigen::Isometry3d tt = Eigen::Isometry3d::Identity();
    tt.translation() = Eigen::Vector3d(scene.object.pose.translation().x(), scene.object.pose.translation().y(),
                                       z0 - 0.5 * kTableThickness);
    t.first->setTransformFromParentBodyNode(tt);
    auto tsn = t.second->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
        std::make_shared<dd::BoxShape>(Eigen::Vector3d(2.0, 2.0, kTableThickness)));
    tsn->getDynamicsAspect()->setFrictionCoeff(opt.table_friction);
    if (with_table) world_->addSkeleton(table_skel_);
    table_on_ = with_table;

    filter_ = std::make_shared<dart::collision::BodyNodeCollisionFilter>();
    for (dd::BodyNode* l : links_) filter_->addBodyNodePairToBlackList(l, t.second);
    solver->getCollisionOption().collisionFilter = filter_;
    solver->getCollisionOption().maxNumContacts = 1000;
  }

  const Pose& palm_in_world() const override { return palm_in_world_; }
  void SetGravityVector(const Vec3& g) override { world_->setGravity(g); }
  void RemoveTable() override {
    if (table_on_) world_->removeSkeleton(table_skel_);
    table_on_ = false;
  }
  void JointState(VecX* q, VecX* qd) const override {
    const int n = static_cast<int>(joints_.size());
    q->resize(n);
    qd->resize(n);
    for (int j = 0; j < n; ++j) {
      (*q)[j] = joints_[j]->getPosition(0);
      (*qd)[j] = joints_[j]->getVelocity(0);
    }
  }
  // DART's joint damping is implicit in the unconstrained step (before the contact impulses);
  // explicit_damping adds -c qd to the joint force instead.
  void SetJointTorques(const VecX& tau, const VecX& damping) override {
    for (size_t j = 0; j < joints_.size(); ++j) {
      if (explicit_damping_) {
        joints_[j]->setForce(0, tau[j] - damping[j] * joints_[j]->getVelocity(0));
      } else {
        joints_[j]->setForce(0, tau[j]);
        joints_[j]->setDampingCoefficient(0, damping[j]);
      }
    }
  }
  void ApplyObjectWrench(const Vec3& force, const Vec3& torque) override {
    object_->addExtForce(force, Eigen::Vector3d::Zero(), /*isForceLocal=*/false, /*isOffsetLocal=*/true);
    object_->addExtTorque(torque, /*isLocal=*/false);
  }
  bool Step() override {
    const double t0 = ThreadCpuSeconds();
    world_->step();  // clears the joint forces and the external wrench
    step_cpu_ += ThreadCpuSeconds() - t0;
    ++steps_;
    const Eigen::Isometry3d tf = object_->getWorldTransform();
    return tf.matrix().allFinite() && object_->getCOMLinearVelocity().allFinite();
  }
  BodyState ObjectBody() const override {
    BodyState s;
    const Eigen::Isometry3d tf = object_->getWorldTransform();
    s.com = tf.translation();
    s.rotation = tf.linear();
    s.velocity = object_->getLinearVelocity();
    s.angular_velocity = object_->getAngularVelocity();
    return s;
  }
  Pose ObjectWorld() const override { return FromIso(object_->getWorldTransform()) * principal_.inverse(); }
  std::vector<Pose> LinkPosesWorld() const override {
    std::vector<Pose> poses;
    for (const dd::BodyNode* l : links_) poses.push_back(FromIso(l->getWorldTransform()));
    return poses;
  }
  // DART reports penetrating contacts only: a link touches when it has one (touch_distance unused).
  double ScanContacts(double, std::vector<char>* touching) override {
    touching->assign(links_.size(), 0);
    double deepest = 0.0;
    const auto& result = world_->getLastCollisionResult();
    for (std::size_t i = 0; i < result.getNumContacts(); ++i) {
      const auto& c = result.getContact(i);
      int sign = 0;
      const int link = HandObject(c, &sign);
      if (link < 0) continue;
      (*touching)[link] = 1;
      deepest = std::max(deepest, c.penetrationDepth);
    }
    return deepest;
  }
  // Contact::force is the force on the first body of the pair (world frame).
  Vec3 HandForceOnObject() const override {
    Vec3 total = Vec3::Zero();
    const auto& result = world_->getLastCollisionResult();
    for (std::size_t i = 0; i < result.getNumContacts(); ++i) {
      const auto& c = result.getContact(i);
      int sign = 0;
      if (HandObject(c, &sign) < 0) continue;
      total += sign * c.force;
    }
    return total;
  }
  int NumHandObjectContacts() const {
    int n = 0, sign = 0;
    const auto& result = world_->getLastCollisionResult();
    for (std::size_t i = 0; i < result.getNumContacts(); ++i)
      if (HandObject(result.getContact(i), &sign) >= 0) ++n;
    return n;
  }
  double step_cpu() const { return step_cpu_; }
  int steps() const { return steps_; }

 private:
  void AddLink(int l, double mu, const DartSetting& setting) {
    const Hand& hand = scene_.hand;
    const Link& link = hand.links[l];
    dd::BodyNode* bn = links_[l];
    bn->setName("link" + std::to_string(l));
    bn->setInertia(dd::Inertia(std::max(link.mass, kMinLinkMass), link.com, link.inertia));
    for (const Shape& sh : link.shapes) {
      dd::ShapePtr shape;
      switch (sh.type) {
        case Shape::Type::kBox: shape = std::make_shared<dd::BoxShape>(sh.box_size); break;
        case Shape::Type::kSphere: shape = std::make_shared<dd::SphereShape>(sh.radius); break;
        case Shape::Type::kCylinder: shape = std::make_shared<dd::CylinderShape>(sh.radius, sh.length); break;
        case Shape::Type::kMesh: throw std::invalid_argument("bench_dart: mesh link shapes are not built");
      }
      auto sn = bn->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(shape);
      sn->setRelativeTransform(Iso(sh.origin));
      auto* dyn = sn->getDynamicsAspect();
      dyn->setFrictionCoeff(mu);
      if (setting.friction_direction.norm() > 0.0) {
        dyn->setFirstFrictionDirectionFrame(dd::Frame::World());
        dyn->setFirstFrictionDirection(setting.friction_direction.normalized());
      }
      shape_link_[sn] = l;
    }
    for (int j : link.child_joints) {
      const Joint& jt = hand.joints[j];
      dd::RevoluteJoint::Properties props;
      props.mName = jt.name;
      props.mAxis = jt.axis.normalized();
      props.mT_ParentBodyToJoint = Iso(jt.origin);
      auto pair = hand_->createJointAndBodyNodePair<dd::RevoluteJoint>(bn, props);
      dd::RevoluteJoint* rj = pair.first;
      if (jt.upper > jt.lower) {
        rj->setPositionLowerLimit(0, jt.lower);
        rj->setPositionUpperLimit(0, jt.upper);
        rj->setLimitEnforcement(true);
      }
      joints_[j] = rj;
      links_[jt.child_link] = pair.second;
      AddLink(jt.child_link, mu, setting);
    }
  }
  // The hand link of a hand-object contact (-1 otherwise); sign +1 when the object is the
  // contact's first body (Contact::force acts on it), -1 when it is the second.
  int HandObject(const dart::collision::Contact& c, int* sign) const {
    const dd::ShapeFrame* a = c.collisionObject1->getShapeFrame();
    const dd::ShapeFrame* b = c.collisionObject2->getShapeFrame();
    const bool a_obj = a->asShapeNode() && a->asShapeNode()->getBodyNodePtr() == object_;
    const bool b_obj = b->asShapeNode() && b->asShapeNode()->getBodyNodePtr() == object_;
    auto link_of = [this](const dd::ShapeFrame* f) {
      const auto it = shape_link_.find(f);
      return it == shape_link_.end() ? -1 : it->second;
    };
    if (a_obj) {
      *sign = 1;
      return link_of(b);
    }
    if (b_obj) {
      *sign = -1;
      return link_of(a);
    }
    return -1;
  }

  const Scene& scene_;
  bool explicit_damping_{false};
  dart::simulation::WorldPtr world_;
  dd::SkeletonPtr hand_, object_skel_, table_skel_;
  std::vector<dd::BodyNode*> links_;
  std::vector<dd::RevoluteJoint*> joints_;
  std::map<const dd::ShapeFrame*, int> shape_link_;
  dd::BodyNode* object_{nullptr};
  std::shared_ptr<dart::collision::BodyNodeCollisionFilter> filter_;
  Pose palm_in_world_{Pose::Identity()}, principal_{Pose::Identity()};
  Vec3 moments_{Vec3::Ones()};
  bool table_on_{false};
  double step_cpu_{0.0};
  int steps_{0};
};


struct DartRun {
  DynamicResult result;
  double cpu_per_step{0.0};  // s, DART's World::step only
  double run_cpu_per_step{0.0};  // s, the whole run (world construction, protocol) per step
  int contacts{0};           // hand-object contacts at the end
};

// GraspSimulator::Simulate (hold_test gravity) on DART.
DartRun Simulate(const SceneFile& file, const DartSetting& setting, const Placement& placement) {
  const Scene& scene = file.scene;
  const DynamicsOptions& opt = file.options.dynamics;
  const bool table = opt.support == Support::kTable;
  const double cpu0 = ThreadCpuSeconds();
  const std::shared_ptr<const SceneGeometry> geometry = BuildSceneGeometry(scene);
  DartWorld world(scene, opt, setting, placement.palm_in_object, placement.q, table);
  DartRun r;
  r.result = JudgeHold(internal::RunProtocol(&world, *geometry, opt, SceneActuation(scene, file.options), table,
                                             Vec3(0, 0, -opt.gravity), file.options.quasistatic.unbalanced_threshold),
                       opt);
  r.result.engine = "dart";
  r.cpu_per_step = world.step_cpu() / std::max(1, world.steps());
  r.run_cpu_per_step = (ThreadCpuSeconds() - cpu0) / std::max(1, world.steps());
  r.contacts = world.NumHandObjectContacts();
  return r;
}

// The pad hand and the pinch of analytic_test.cc (tests/dynamics/pad_hand.h).
constexpr double kG = 9.81;
using testing_dyn::kJointX;
using testing_dyn::kLever;
using testing_dyn::kPadRadius;
using testing_dyn::kMomentArm;
using testing_dyn::kPinchMass;
using testing_dyn::MakePadHand;
using testing_dyn::TendonFor;
const Vec3 kPinchBox = testing_dyn::PinchBox();
Placement At(const SceneFile& scene, const Pose& palm) { return testing_dyn::PadPlacement(scene.scene, palm); }

struct Row {
  std::string name, expected, figure;
  bool pass{false};
};

void PrintTable(const DartSetting& s, const std::vector<Row>& rows) {
  std::printf("\n## DART 6.12, %s\n\n| case | expected | DART | pass |\n|---|---|---|---|\n", s.name.c_str());
  for (const Row& r : rows)
    std::printf("| %s | %s | %s | %s |\n", r.name.c_str(), r.expected.c_str(), r.figure.c_str(),
                r.pass ? "pass" : "FAIL");
  std::fflush(stdout);
}

std::string Fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof(buf), f, a, b, c, d);
  return buf;
}

std::vector<Row> RunCases(const DartSetting& setting, bool sdm) {
  std::vector<Row> rows;
  auto pinch = [&](double mu, double force, bool early_end = true) {
    SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(2, false), kPinchBox, kPinchMass, mu);
    scene.options.dynamics.early_end = early_end;
    scene.options.quasistatic.tendon_force = TendonFor(force);
    const Pose palm = testing_dyn::PalmPose(-Vec3::UnitY(), Vec3::UnitX(), Vec3(0, kLever, 0));
    DartRun r = Simulate(scene, setting, At(scene, palm));
    std::printf("  pinch mu %.4f: %s, %s; pen %.3f mm, %d contacts, %.1f us/step\n", mu, VerdictName(r.result.verdict),
                r.result.message.c_str(), r.result.max_penetration * 1e3, r.contacts, r.cpu_per_step * 1e6);
    return r;
  };
  // (a) switching mu by bisection.
  const double force = 2.0, mu_star = kPinchMass * kG / (2.0 * force);
  {
    double lo = 0.9 * mu_star, hi = 1.1 * mu_star;
    const bool above = pinch(hi, force).result.verdict == Verdict::kHeld;
    const bool below = pinch(lo, force).result.verdict != Verdict::kHeld;
    Row row{"pinch switching mu (held 1.1 mu*, dropped 0.9 mu*, 4 halvings)", Fmt("mu* = %.4f, ratio 1 +- 0.1", mu_star),
            "", false};
    // Outside that bracket, the bracket is found first (steps of 10%), then halved as well.
    bool bracketed = above && below;
    std::string outside;
    if (above && !below) {
      outside = "held at 0.9 mu*";
      for (int i = 0; i < 10 && !bracketed; ++i) {
        hi = lo;
        lo *= 0.9;
        bracketed = pinch(lo, force).result.verdict != Verdict::kHeld;
      }
    } else if (!above && below) {
      outside = "dropped at 1.1 mu*";
      for (int i = 0; i < 10 && !bracketed; ++i) {
        lo = hi;
        hi *= 1.1;
        bracketed = pinch(hi, force).result.verdict == Verdict::kHeld;
      }
    } else if (!above) {
      outside = "dropped at 1.1 mu* and held at 0.9 mu*";
    }
    if (bracketed) {
      for (int i = 0; i < 4; ++i) {
        const double mid = 0.5 * (lo + hi);
        (pinch(mid, force).result.verdict == Verdict::kHeld ? hi : lo) = mid;
      }
      const double sw = 0.5 * (lo + hi);
      row.figure = Fmt("in (%.4f, %.4f]: ratio %.3f", lo, hi, sw / mu_star);
      row.pass = above && below && std::abs(sw / mu_star - 1.0) <= 0.1;
    }
    if (!outside.empty()) row.figure = outside + (row.figure.empty() ? "" : "; switch " + row.figure);
    rows.push_back(row);
  }
  // (b) creep at 2 mu* (the tests' protocol: the hold may end once settled; then the slip speed
  // is the settled creep rate), and over the full 1.5 s hold; (f) CPU per step of that pinch.
  {
    const DartRun r = pinch(2.0 * mu_star, force);
    const DartRun full = pinch(2.0 * mu_star, force, /*early_end=*/false);
    rows.push_back({"creep of the pinch at 2 mu* (last 0.5 s)", "held, < 0.1 mm/s",
                    std::string(VerdictName(r.result.verdict)) + Fmt(", %.4f mm/s (full hold: %.4f mm/s, moved %.4f mm)",
                                                                     r.result.slip_speed * 1e3,
                                                                     full.result.slip_speed * 1e3,
                                                                     full.result.displacement * 1e3),
                    r.result.verdict == Verdict::kHeld && r.result.slip_speed < 1e-4 &&
                        full.result.verdict == Verdict::kHeld && full.result.slip_speed < 1e-4});
    double best = full.cpu_per_step, best_run = full.run_cpu_per_step;
    for (int k = 0; k < 2; ++k) {
      const DartRun again = pinch(2.0 * mu_star, force, false);
      best = std::min(best, again.cpu_per_step);
      best_run = std::min(best_run, again.run_cpu_per_step);
    }
    rows.push_back({"CPU per step of that pinch (full hold, best of 3)", "-",
                    Fmt("%.1f us stepping, %.1f us the whole run (%.0f steps)", best * 1e6, best_run * 1e6,
                        static_cast<double>(full.result.steps)),
                    true});
  }
  // (c) the 200 g box in the palm at mu = 0.
  {
    const Vec3 size(kPinchBox.x(), 0.04, 0.12);
    SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(2, true), size, 0.2, 0.0);
    scene.options.quasistatic.tendon_force = TendonFor(1.0);
    const Pose palm = testing_dyn::PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 0, -0.5 * size.z()));
    const DartRun r = Simulate(scene, setting, At(scene, palm));
    const bool palm_first = !r.result.touching_links.empty() && r.result.touching_links.front() == 0;
    std::printf("  box in the palm: %s, %s\n", VerdictName(r.result.verdict), r.result.message.c_str());
    rows.push_back({"200 g box in the palm, mu = 0", "held, the palm touching",
                    std::string(VerdictName(r.result.verdict)) + (palm_first ? ", the palm touching" : ", palm not touching"),
                    r.result.verdict == Verdict::kHeld && palm_first});
  }
  // (d) one lever pushing the 1 kg box on the table, frictionless pad: F = r alpha / L.
  {
    const SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(1, false), Vec3(0.06, 0.06, 0.06), 1.0, 0.0);
    const DynamicsOptions opt;
    const Pose palm = testing_dyn::PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0.03 + kPadRadius - kJointX, 0, -kLever));
    DartWorld world(scene.scene, opt, setting, palm, VecX::Zero(1), /*with_table=*/true);
    world.SetGravity(kG);
    const double alpha = TendonFor(2.0), expected = kMomentArm * alpha / kLever;
    const double dt = scene.options.dynamics.timestep;
    const int steps = static_cast<int>(std::lround(0.6 / dt)), average = static_cast<int>(std::lround(0.1 / dt));
    Vec3 sum = Vec3::Zero();
    bool ok = true;
    for (int s = 0; s < steps && ok; ++s) {
      const double ramp = std::min(1.0, s * dt / 0.2);
      world.SetJointTorques(VecX::Constant(1, kMomentArm * alpha * ramp), VecX::Constant(1, 0.002));
      ok = world.Step();
      if (s >= steps - average) sum += world.HandForceOnObject();
    }
    const Vec3 f = sum / average;
    const double moved = world.ObjectBody().com.norm();
    std::printf("  finger push: force (%.4f, %.4f, %.4f) N, box moved %.3f mm\n", f.x(), f.y(), f.z(), moved * 1e3);
    rows.push_back({"lever pushing a 1 kg box on the table, frictionless pad", Fmt("F = r alpha / L = %.4f N", expected),
                    Fmt("%.4f N, box moved %.3f mm", -f.x(), moved * 1e3),
                    ok && std::abs(-f.x() / expected - 1.0) <= 0.03 && moved < 1e-3});
  }
  // (e) the box rests on the table, then falls freely once it is taken away.
  {
    const SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(2, true), Vec3(0.05, 0.05, 0.05), 0.3, 0.5);
    const DynamicsOptions opt;
    const Pose palm = testing_dyn::PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(1.0, 1.0, 1.0));
    DartWorld world(scene.scene, opt, setting, palm, VecX::Zero(2), /*with_table=*/true);
    world.SetGravity(kG);
    const double dt = scene.options.dynamics.timestep;
    const int steps = static_cast<int>(std::lround(0.2 / dt));
    const Vec3 on_table = world.ObjectBody().com;
    for (int s = 0; s < steps; ++s) {
      world.SetJointTorques(VecX::Zero(2), VecX::Zero(2));
      world.Step();
    }
    const Vec3 start = world.ObjectBody().com;
    const double rest = (start - on_table).norm(), rest_v = world.ObjectBody().velocity.norm();
    world.RemoveTable();
    const Vec3 v0 = world.ObjectBody().velocity;
    for (int s = 0; s < steps; ++s) {
      world.SetJointTorques(VecX::Zero(2), VecX::Zero(2));
      world.Step();
    }
    const double t = steps * dt;
    const BodyState b = world.ObjectBody();
    const double v = -(b.velocity.z() - v0.z()), fall = start.z() - b.com.z() + v0.z() * t;
    const bool pass = rest < 1e-4 && rest_v < 1e-3 && std::abs(v - kG * t) <= 1e-3 * kG * t &&
                      std::abs(fall - 0.5 * kG * t * t) <= 0.5 * kG * t * dt + 1e-5;
    rows.push_back({"box on the table 0.2 s, then the table away 0.2 s",
                    Fmt("rests < 0.1 mm; v = g t = %.5f m/s, z = %.5f m", kG * t, 0.5 * kG * t * t),
                    Fmt("rests %.4f mm; v %.5f m/s, z %.5f m", rest * 1e3, v, fall), pass});
  }
  // The SDM hand's side pinch of a 200 g, 60 mm cube (boxes in DART; a mesh cube in the tests).
  if (sdm) {
    std::string fig;
    bool pass = true;
    for (double mu : {0.04, 0.15, 0.3}) {
      SceneFile scene = testing_dyn::MakeBoxScene(testing_dyn::MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, mu);
      const DartRun r = Simulate(scene, setting, PlacementAt(scene.scene, testing_dyn::PalmPose(Vec3::UnitX(), Vec3::UnitY(),
                                                                                          Vec3(-0.030, 0, 0))));
      std::printf("  side pinch of the cube at mu %.2f: %s, %s; %d contacts\n", mu, VerdictName(r.result.verdict),
                  r.result.message.c_str(), r.contacts);
      fig += Fmt("%.2f ", mu) + VerdictName(r.result.verdict) + Fmt(" (%.0f contacts)", static_cast<double>(r.contacts));
      fig += mu < 0.3 ? "; " : "";
      pass = pass && (r.result.verdict == Verdict::kHeld) == (mu > 0.1);
    }
    // Where it starts to hold: mu = 0.05 .. 0.14 in steps of 0.01 (Bullet holds from 0.10, MuJoCo from 0.08).
    double holds_from = -1.0;
    for (int k = 14; k >= 5; --k) {
      SceneFile scene = testing_dyn::MakeBoxScene(testing_dyn::MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 0.01 * k);
      const DartRun r = Simulate(scene, setting, PlacementAt(scene.scene, testing_dyn::PalmPose(Vec3::UnitX(), Vec3::UnitY(),
                                                                                          Vec3(-0.030, 0, 0))));
      if (r.result.verdict != Verdict::kHeld) break;
      holds_from = 0.01 * k;
    }
    fig += holds_from > 0.0 ? Fmt("; holds from %.2f", holds_from) : "; not held at 0.14";
    rows.push_back({"SDM hand, side pinch of a 200 g, 60 mm cube", "dropped at mu 0.04, held at 0.15 and 0.3", fig, pass});
  }
  return rows;
}

// CPU per step of the same pinch (2 mu*, full hold) on the product's engines, through
// GraspSimulator: the whole run (world construction and protocol) per step, best of 3.
void PrintProductEngines() {
  const double mu = 2.0 * kPinchMass * kG / (2.0 * 2.0);
  std::printf("\n## The same pinch on the product's engines (2 mu*, full hold, best of 3)\n\n"
              "| engine | verdict | creep | CPU per step (whole run) |\n|---|---|---|---|\n");
  for (DynamicsEngine e : {DynamicsEngine::kBullet, DynamicsEngine::kMujoco}) {
    SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(2, false), kPinchBox, kPinchMass, mu);
    scene.options.quasistatic.tendon_force = TendonFor(2.0);
    scene.options.dynamics.early_end = false;
    scene.options.dynamics.engine = e;
    GraspSimulator sim(scene.scene, scene.options);
    const Placement p = At(scene, testing_dyn::PalmPose(-Vec3::UnitY(), Vec3::UnitX(), Vec3(0, kLever, 0)));
    double best = 1e9;
    DynamicResult r;
    for (int k = 0; k < 3; ++k) {
      r = sim.Simulate(p, SceneActuation(scene.scene, scene.options));
      best = std::min(best, r.cpu_seconds / std::max(1, r.steps));
    }
    std::printf("| %s | %s | %.4f mm/s | %.1f us (%d steps) |\n", OptionToString(e), VerdictName(r.verdict),
                r.slip_speed * 1e3, best * 1e6, r.steps);
  }
  std::fflush(stdout);
}

}  // namespace
}  // namespace graspsim

int main(int argc, char** argv) {
  using namespace graspsim;
  bool quick = false, sdm = true;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--no-sdm") == 0) sdm = false;
    else {
      std::fprintf(stderr, "usage: bench_dart [--quick] [--no-sdm]\n");
      return 2;
    }
  }
  {
    const auto world = dart::simulation::World::create();
    const auto* solver = dynamic_cast<const dart::constraint::BoxedLcpConstraintSolver*>(world->getConstraintSolver());
    const auto second = solver ? solver->getSecondaryBoxedLcpSolver() : nullptr;
    const auto detector = world->getConstraintSolver()->getCollisionDetector();
    const auto* fcl = dynamic_cast<const dart::collision::FCLCollisionDetector*>(detector.get());
    std::printf("DART's default constraint solver: %s, boxed LCP solver %s, secondary %s; collision detector %s%s\n",
                solver ? "BoxedLcpConstraintSolver" : "other",
                solver ? solver->getBoxedLcpSolver()->getType().c_str() : "-", second ? second->getType().c_str() : "none",
                detector->getType().c_str(),
                fcl ? (fcl->getPrimitiveShapeType() == dart::collision::FCLCollisionDetector::MESH
                           ? " (primitives as meshes)"
                           : " (analytic primitives)")
                    : "");
  }
  std::printf("DART 6.12: contact ERP %g, CFM %g, "
              "error allowance %g m, max error-reduction velocity %g m/s (DART's defaults)\n",
              dart::constraint::ContactConstraint::getErrorReductionParameter(),
              dart::constraint::ContactConstraint::getConstraintForceMixing(),
              dart::constraint::ContactConstraint::getErrorAllowance(),
              dart::constraint::ContactConstraint::getMaxErrorReductionVelocity());
  const Vec3 def = Vec3::Zero(), turned(0, 1, 1);
  std::vector<DartSetting> settings = {
      {Collider::kFclMesh, def, false, "FCL with primitives as meshes (DART's default), implicit damping, default pyramid"}};
  if (!quick) {
    settings.push_back({Collider::kFclPrimitive, def, false, "FCL analytic primitives, implicit damping, default pyramid"});
    settings.push_back({Collider::kDart, def, false, "DART's own detector, implicit damping, default pyramid"});
    settings.push_back({Collider::kDart, def, true, "DART's own detector, explicit damping, default pyramid"});
    settings.push_back({Collider::kDart, turned, true,
                        "DART's own detector, explicit damping, pyramid turned 45 deg about the pad normal"});
  }
  try {
    PrintProductEngines();
    for (const DartSetting& s : settings) {
      std::printf("\n# %s\n", s.name.c_str());
      PrintTable(s, RunCases(s, sdm));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dart: %s\n", e.what());
    return 1;
  }
  return 0;
}
