#include "dynamics/bullet/bullet_world.h"

#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/scene.h"
#include "dynamics/bullet/bullet_math.h"
#include "dynamics/bullet/separation.h"

namespace graspsim::internal {
namespace {

using bt::FromBt;
using bt::ToBt;
using bt::ToBtQuaternion;

// Collision filter groups.
constexpr int kHandGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kTableGroup = 1 << 8;
// btCollisionObject::getUserIndex2() tags.
constexpr int kHandTag = 1;
constexpr int kObjectTag = 2;
constexpr int kTableTag = 3;

// The mass Bullet gets for link l (kg).
double LinkMass(const Hand& hand, int l) { return std::max(hand.links[l].mass, kMinMass); }

// The contact processing threshold Bullet gets (it takes the smaller of a pair's two; its
// default, BT_LARGE_FLOAT, stands for infinity).
btScalar ProcessingThreshold(const DynamicsOptions& options) {
  return std::min<double>(options.contact_processing_threshold, BT_LARGE_FLOAT);
}

// The test before Bullet's convex-convex algorithm for box-hull and hull-hull pairs
// (DynamicsOptions::separation_pretest). Bullet runs GJK for every such pair whose bounding boxes
// overlap and reports a point only when the margin-expanded shapes are closer than the two margins
// plus the manifold's breaking threshold (and the result's closest-point threshold), i.e. when the
// distance between the shapes' margin-free cores (a box less its margin, a hull's vertices), which
// GJK bounds from above, is below twice the margins plus those thresholds. When a separating axis
// shows the cores farther apart than that (BoxHullCoresApart, HullsCoresApart), GJK cannot report a
// point: then the step only refreshes the pair's manifold, as Bullet does after a GJK that found
// nothing, and the contacts are the same bit for bit. The first call of a pair (which makes its
// manifold), and pairs whose manifold is not their own, go to Bullet.
class PretestAlgorithm final : public btCollisionAlgorithm {
 public:
  PretestAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, btCollisionAlgorithm* inner)
      : btCollisionAlgorithm(ci), inner_(inner) {}
  ~PretestAlgorithm() override {
    inner_->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(inner_);
  }
  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* out) override {
    btManifoldArray& own = own_;
    own.resize(0);
    inner_->getAllContactManifolds(own);
    if (own.size() == 1 && Apart(w0, w1, own[0]->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold)) {
      out->setPersistentManifold(own[0]);
      out->refreshContactPoints();
      return;
    }
    inner_->processCollision(w0, w1, info, out);
  }
  btScalar calculateTimeOfImpact(btCollisionObject* a, btCollisionObject* b, const btDispatcherInfo& info,
                                 btManifoldResult* out) override {
    return inner_->calculateTimeOfImpact(a, b, info, out);
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override { inner_->getAllContactManifolds(manifolds); }

 private:
  // Whether the pair's cores lie farther apart than twice the margins plus `threshold`. A pair
  // algorithm always sees the same two shapes; a hull's vertex box is the one BulletShapes keeps
  // with it (HullBoundsOf), else computed here once.
  bool Apart(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1, double threshold) {
    const btCollisionShape* s0 = w0->getCollisionShape();
    const btCollisionShape* s1 = w1->getCollisionShape();
    const double gap = 2 * (s0->getMargin() + s1->getMargin()) + threshold;
    const bool box0 = s0->getShapeType() == BOX_SHAPE_PROXYTYPE, box1 = s1->getShapeType() == BOX_SHAPE_PROXYTYPE;
    if (!bounds_set_) {
      bounds_set_ = true;
      for (int k = 0; k < 2; ++k) {
        const btCollisionShape* s = k == 0 ? s0 : s1;
        if (s->getShapeType() != CONVEX_HULL_SHAPE_PROXYTYPE) continue;
        bounds_[k] = HullBoundsOf(*static_cast<const btConvexHullShape*>(s));
        if (!bounds_[k]) {
          own_bounds_[k] = std::make_unique<HullBounds>(HullVertexBounds(*static_cast<const btConvexHullShape*>(s)));
          bounds_[k] = own_bounds_[k].get();
        }
      }
    }
    if (box0 || box1) {
      const btCollisionObjectWrapper* bw = box0 ? w0 : w1;
      const btCollisionObjectWrapper* hw = box0 ? w1 : w0;
      return BoxHullCoresApart(*static_cast<const btBoxShape*>(bw->getCollisionShape()), bw->getWorldTransform(),
                               *static_cast<const btConvexHullShape*>(hw->getCollisionShape()), hw->getWorldTransform(),
                               gap, bounds_[box0 ? 1 : 0]);
    }
    return HullsCoresApart(*static_cast<const btConvexHullShape*>(s0), w0->getWorldTransform(), *bounds_[0],
                           *static_cast<const btConvexHullShape*>(s1), w1->getWorldTransform(), *bounds_[1], gap);
  }

  btCollisionAlgorithm* inner_;
  btManifoldArray own_;  // the inner algorithm's own manifold, reused between steps
  const HullBounds* bounds_[2]{nullptr, nullptr};  // the hulls' vertex boxes (null for a box)
  std::unique_ptr<HullBounds> own_bounds_[2];      // those not kept with their shape
  bool bounds_set_{false};
};

// Makes Bullet's own algorithm for the pair and puts the test in front of it.
class PretestCreateFunc final : public btCollisionAlgorithmCreateFunc {
 public:
  explicit PretestCreateFunc(btCollisionAlgorithmCreateFunc* bullet) : bullet_(bullet) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* w0,
                                                 const btCollisionObjectWrapper* w1) override {
    btCollisionAlgorithm* inner = bullet_->CreateCollisionAlgorithm(ci, w0, w1);
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(PretestAlgorithm));
    return new (mem) PretestAlgorithm(ci, inner);
  }

 private:
  btCollisionAlgorithmCreateFunc* bullet_;
};

}  // namespace

BulletWorld::BulletWorld(const SceneGeometry& geometry, const BulletShapes& shapes, const DynamicsOptions& options,
                         btDefaultCollisionConfiguration* config, const Pose& palm_in_object,
                         const VecX& q, bool with_table)
    : shapes_(shapes),
      scene_(geometry.scene()),
      options_(options),
      dispatcher_(config),
      world_(&dispatcher_, &broadphase_, &solver_, config) {
  world_.setGravity(btVector3(0, 0, 0));
  btContactSolverInfo& info = world_.getSolverInfo();
  info.m_numIterations = std::max(1, options_.solver_iterations);
  info.m_timeStep = options_.timestep;
  info.m_leastSquaresResidualThreshold = options.solver_residual;
  if (options.separation_pretest) {
    pretest_ = std::make_unique<PretestCreateFunc>(
        config->getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
    dispatcher_.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, pretest_.get());
    dispatcher_.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, pretest_.get());
    hull_pretest_ = std::make_unique<PretestCreateFunc>(
        config->getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE));
    dispatcher_.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE,
                                            hull_pretest_.get());
  }
  palm_in_world_ = scene_.object.pose * palm_in_object;
  BuildHand(q);
  BuildObject();
  if (with_table) BuildTable();
}

BulletWorld::~BulletWorld() {
  if (table_) world_.removeCollisionObject(table_.get());
  if (object_) world_.removeRigidBody(object_.get());
  for (auto& limit : limits_) world_.removeMultiBodyConstraint(limit.get());
  for (auto& col : colliders_) world_.removeCollisionObject(col.get());
  if (hand_) world_.removeMultiBody(hand_.get());
}

void BulletWorld::RemoveTable() {
  if (!table_) return;
  world_.removeCollisionObject(table_.get());
  table_.reset();
}

Pose BulletWorld::ObjectWorld() const {
  return FromBt(object_->getCenterOfMassTransform()) * shapes_.object_body().frame.pose.inverse();
}

void BulletWorld::JointState(VecX* q, VecX* qd) const {
  const int n = hand_->getNumLinks();
  q->resize(n);
  qd->resize(n);
  for (int j = 0; j < n; ++j) {
    (*q)[j] = hand_->getJointPos(j);
    (*qd)[j] = hand_->getJointVel(j);
  }
}

void BulletWorld::SetJointTorques(const VecX& tau, const VecX& damping) {
  for (int j = 0; j < hand_->getNumLinks(); ++j) hand_->addJointTorque(j, tau[j] - damping[j] * hand_->getJointVel(j));
}

void BulletWorld::ApplyObjectWrench(const Vec3& force, const Vec3& torque) {
  object_->applyCentralForce(ToBt(force));
  object_->applyTorque(ToBt(torque));
}

bool BulletWorld::Step() {
  const double dt = options_.timestep;
  world_.stepSimulation(dt, 0, dt);
  const btTransform& t = object_->getCenterOfMassTransform();
  const btVector3& o = t.getOrigin();
  const btMatrix3x3& b = t.getBasis();
  bool ok = std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z());
  for (int i = 0; i < 3; ++i) ok = ok && std::isfinite(b[i].x()) && std::isfinite(b[i].y()) && std::isfinite(b[i].z());
  return ok;
}

BodyState BulletWorld::ObjectBody() const {
  BodyState s;
  const btTransform& t = object_->getCenterOfMassTransform();
  s.com = FromBt(t.getOrigin());
  s.rotation = FromBt(t).linear();
  s.velocity = FromBt(object_->getLinearVelocity());
  s.angular_velocity = FromBt(object_->getAngularVelocity());
  return s;
}

std::vector<Pose> BulletWorld::LinkPosesWorld() const {
  const Hand& hand = scene_.hand;
  std::vector<Pose> poses(hand.links.size());
  poses[0] = palm_in_world_;
  for (int j = 0; j < hand.NumJoints(); ++j) {
    const int c = hand.joints[j].child_link;
    poses[c] = FromBt(hand_->getLink(j).m_cachedWorldTransform) * shapes_.link_body(c).frame.pose.inverse();
  }
  return poses;
}

double BulletWorld::ScanContacts(double touch_distance, std::vector<char>* touching) {
  touching->assign(scene_.hand.links.size(), 0);
  double deepest = 0.0;
  const int n = dispatcher_.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher_.getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const btCollisionObject* other = nullptr;
    if (a->getUserIndex2() == kObjectTag) other = b;
    else if (b->getUserIndex2() == kObjectTag) other = a;
    if (!other || other->getUserIndex2() != kHandTag) continue;
    const int link = other->getUserIndex();
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const double d = m->getContactPoint(p).getDistance();
      if (d <= touch_distance) (*touching)[link] = 1;
      deepest = std::max(deepest, -d);
    }
  }
  return deepest;
}

Vec3 BulletWorld::HandForceOnObject() const {
  Vec3 total = Vec3::Zero();
  btCollisionDispatcher& dispatcher = const_cast<btCollisionDispatcher&>(dispatcher_);
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    const bool object_a = m->getBody0()->getUserIndex2() == kObjectTag;
    const btCollisionObject* other = object_a ? m->getBody1() : m->getBody0();
    if (!object_a && m->getBody1()->getUserIndex2() != kObjectTag) continue;
    if (other->getUserIndex2() != kHandTag) continue;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      // The impulse on body A is +normal (m_normalWorldOnB points from B to A).
      const btVector3 j = pt.m_normalWorldOnB * pt.m_appliedImpulse + pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                          pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
      total += (object_a ? 1.0 : -1.0) * FromBt(j);
    }
  }
  return total / options_.timestep;
}

void BulletWorld::SetupCollider(btMultiBodyLinkCollider* col, btCollisionShape* shape, int hand_link) {
  col->setCollisionShape(shape);
  col->setFriction(scene_.contact.friction);
  col->setRestitution(0.0);
  col->setRollingFriction(0.0);
  col->setSpinningFriction(0.0);
  col->setUserIndex(hand_link);
  col->setUserIndex2(kHandTag);
  col->setActivationState(DISABLE_DEACTIVATION);
  col->setContactProcessingThreshold(ProcessingThreshold(options_));
}

void BulletWorld::BuildHand(const VecX& q) {
  const Hand& hand = scene_.hand;
  const int n = hand.NumJoints();
  const BulletBody& palm = shapes_.link_body(0);
  hand_ = std::make_unique<btMultiBody>(n, LinkMass(hand, 0), ToBt(palm.frame.moments),
                                        /*fixedBase=*/true, /*canSleep=*/false);
  hand_->setBaseWorldTransform(ToBt(palm_in_world_ * palm.frame.pose));
  for (int j = 0; j < n; ++j) {
    const Joint& jt = hand.joints[j];
    const BulletBody& parent = shapes_.link_body(jt.parent_link);
    const BulletBody& child = shapes_.link_body(jt.child_link);
    const int parent_index = hand.links[jt.parent_link].parent_joint;  // -1 for the palm
    const Mat3& rp = parent.frame.pose.linear();
    const Mat3& rc = child.frame.pose.linear();
    // Child body orientation in the parent body frame at q = 0; Bullet wants its inverse.
    const Mat3 child_in_parent = rp.transpose() * jt.origin.linear() * rc;
    const Vec3 pivot_from_parent_com = rp.transpose() * (jt.origin.translation() - parent.frame.pose.translation());
    const Vec3 child_com_from_pivot = rc.transpose() * child.frame.pose.translation();
    const Vec3 axis = rc.transpose() * jt.axis.normalized();
    hand_->setupRevolute(j, LinkMass(hand, jt.child_link), ToBt(child.frame.moments), parent_index,
                         ToBtQuaternion(child_in_parent.transpose()), ToBt(axis),
                         ToBt(pivot_from_parent_com), ToBt(child_com_from_pivot),
                         /*disableParentCollision=*/true);
  }
  hand_->finalizeMultiDof();
  hand_->setHasSelfCollision(false);
  hand_->setLinearDamping(0.0);
  hand_->setAngularDamping(0.0);
  hand_->setUseGyroTerm(true);
  for (int j = 0; j < n; ++j) {
    hand_->setJointPos(j, q[j]);
    hand_->setJointVel(j, 0.0);
  }
  world_.addMultiBody(hand_.get());

  if (palm.shape) {
    colliders_.push_back(std::make_unique<btMultiBodyLinkCollider>(hand_.get(), -1));
    btMultiBodyLinkCollider* col = colliders_.back().get();
    SetupCollider(col, palm.shape, 0);
    col->setWorldTransform(ToBt(palm_in_world_ * palm.frame.pose));
    col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    world_.addCollisionObject(col, kHandGroup, kObjectGroup);
    hand_->setBaseCollider(col);
  }
  for (int j = 0; j < n; ++j) {
    const int c = hand.joints[j].child_link;
    const BulletBody& link = shapes_.link_body(c);
    if (!link.shape) continue;
    colliders_.push_back(std::make_unique<btMultiBodyLinkCollider>(hand_.get(), j));
    btMultiBodyLinkCollider* col = colliders_.back().get();
    SetupCollider(col, link.shape, c);
    world_.addCollisionObject(col, kHandGroup, kObjectGroup);
    hand_->getLink(j).m_collider = col;
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  hand_->forwardKinematics(scratch_q, scratch_m);
  hand_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

  for (int j = 0; j < n; ++j) {
    const Joint& jt = hand.joints[j];
    if (!(jt.upper > jt.lower)) continue;
    limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(hand_.get(), j, jt.lower, jt.upper));
    world_.addMultiBodyConstraint(limits_.back().get());
  }
}

void BulletWorld::BuildObject() {
  const BulletBody& body = shapes_.object_body();
  const Pose body_world = scene_.object.pose * body.frame.pose;
  btRigidBody::btRigidBodyConstructionInfo ci(scene_.object.mass_properties.mass, nullptr, body.shape,
                                              ToBt(body.frame.moments));
  ci.m_startWorldTransform = ToBt(body_world);
  ci.m_friction = 1.0;  // the pair's friction is the link's (product rule)
  ci.m_restitution = 0.0;
  ci.m_rollingFriction = 0.0;
  ci.m_spinningFriction = 0.0;
  ci.m_linearDamping = 0.0;
  ci.m_angularDamping = 0.0;
  ci.m_linearSleepingThreshold = 0.0;
  ci.m_angularSleepingThreshold = 0.0;
  object_ = std::make_unique<btRigidBody>(ci);
  object_->setActivationState(DISABLE_DEACTIVATION);
  object_->setContactProcessingThreshold(ProcessingThreshold(options_));
  object_->setUserIndex(-1);
  object_->setUserIndex2(kObjectTag);
  world_.addRigidBody(object_.get(), kObjectGroup, kHandGroup | kTableGroup);
}

void BulletWorld::BuildTable() {
  // Plane at the object's lowest point, lowered by the hull margin (which the plane contact
  // counts) so that the object rests on it without a start-up push.
  double z0 = std::numeric_limits<double>::infinity();
  for (const MeshPart& part : scene_.object.mesh.parts)
    for (const Vec3& v : part.vertices) z0 = std::min(z0, (scene_.object.pose * v).z());
  table_ = std::make_unique<btCollisionObject>();
  // btCollisionObject takes a non-const shape; the plane shape is never changed by a world.
  table_->setCollisionShape(const_cast<btStaticPlaneShape*>(shapes_.table_shape()));
  table_->setWorldTransform(
      btTransform(btQuaternion::getIdentity(), btVector3(0, 0, z0 - shapes_.margin())));
  table_->setFriction(options_.table_friction);
  table_->setRestitution(0.0);
  table_->setUserIndex2(kTableTag);
  table_->setContactProcessingThreshold(ProcessingThreshold(options_));
  world_.addCollisionObject(table_.get(), kTableGroup, kObjectGroup);
}


}  // namespace graspsim::internal
