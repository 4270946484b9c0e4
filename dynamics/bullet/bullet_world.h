// One Bullet world of the dynamic check (internal to dynamics: Bullet types): the hand as a
// fixed-base btMultiBody, the object as a rigid body, optionally a table, all over the scene's
// shared Bullet shapes (bullet_shapes.h). Built fresh for every run, so runs are independent.
//
// Modelling notes:
// - Bullet is built in double precision (BT_USE_DOUBLE_PRECISION from pkg-config bullet-float64).
// - Bodies sit at their principal frames (core/geometry.h); massless links get kMinMass.
// - Friction: Bullet combines two bodies' friction by product (btManifoldResult), so the hand's
//   colliders carry scene.contact.friction and the object 1.0: the pair's friction is mu. The
//   table carries DynamicsOptions::table_friction.
// - Hand self-collision is off; the palm collides with the object; the table touches the object only.
// - Bullet's own velocity damping is zero; joint damping is applied as a joint torque (explicit).
// - Box-hull and hull-hull pairs that a separating axis proves apart skip Bullet's GJK for the
//   step (DynamicsOptions::separation_pretest, BoxHullCoresApart, HullsCoresApart); the contacts
//   are the same.
// - Manifold points farther apart than DynamicsOptions::contact_processing_threshold give the
//   solver no rows (every collider's contact processing threshold).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <vector>

#include "core/geometry.h"
#include "dynamics/bullet/bullet_shapes.h"
#include "dynamics/dynamics_options.h"
#include "dynamics/engine_world.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "graspsim's dynamics needs Bullet in double precision (pkg-config bullet-float64)"
#endif

namespace graspsim::internal {

constexpr double kMinMass = 1e-4;  // kg, floor for massless links (Featherstone needs mass)

class BulletWorld final : public EngineWorld {
 public:
  // The hand with its palm at `palm_in_object` and joints at `q`, the object at its scene pose;
  // `shapes` are BulletShapes::Of(geometry, options).
  BulletWorld(const SceneGeometry& geometry, const BulletShapes& shapes, const DynamicsOptions& options,
              btDefaultCollisionConfiguration* config, const Pose& palm_in_object, const VecX& q,
              bool with_table);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  btMultiBodyDynamicsWorld& world() { return world_; }
  btMultiBody& hand() { return *hand_; }
  btRigidBody& object() { return *object_; }
  const Pose& palm_in_world() const override { return palm_in_world_; }

  void SetGravityVector(const Vec3& g) override { world_.setGravity(btVector3(g.x(), g.y(), g.z())); }
  void RemoveTable() override;
  void JointState(VecX* q, VecX* qd) const override;
  // Adds tau_j - damping_j qd_j to each joint (Bullet clears applied torques after a step).
  void SetJointTorques(const VecX& tau, const VecX& damping) override;
  void ApplyObjectWrench(const Vec3& force, const Vec3& torque) override;
  bool Step() override;
  BodyState ObjectBody() const override;
  Pose ObjectWorld() const override;
  std::vector<Pose> LinkPosesWorld() const override;
  // Scans the hand-object contact manifolds: returns the deepest penetration (m) and marks the
  // hand links with a contact closer than `touch_distance`.
  double ScanContacts(double touch_distance, std::vector<char>* touching) override;
  // Normal and friction impulses of the hand-object manifold points over the step, / dt.
  Vec3 HandForceOnObject() const override;

 private:
  void SetupCollider(btMultiBodyLinkCollider* col, btCollisionShape* shape, int hand_link);
  void BuildHand(const VecX& q);
  void BuildObject();
  void BuildTable();

  const BulletShapes& shapes_;
  const Scene& scene_;
  const DynamicsOptions& options_;
  std::unique_ptr<btCollisionAlgorithmCreateFunc> pretest_;       // box-hull pairs (separation_pretest)
  std::unique_ptr<btCollisionAlgorithmCreateFunc> hull_pretest_;  // hull-hull pairs
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  Pose palm_in_world_{Pose::Identity()};
  std::unique_ptr<btMultiBody> hand_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::unique_ptr<btRigidBody> object_;
  std::unique_ptr<btCollisionObject> table_;
};

}  // namespace graspsim::internal
