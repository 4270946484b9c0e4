// Bullet adapter of the dynamic cross-check (see dynamic_grasp.h for the protocol).
//
// Modelling notes:
// - Bullet is built in double precision (BT_USE_DOUBLE_PRECISION from pkg-config bullet-float64).
// - Bodies: Bullet wants a body frame at the centre of mass with principal axes (diagonal
//   inertia). Every hand link and the object get such a frame, computed from the link's (or
//   core's MassProperties') com and inertia tensor; shapes and joints are expressed in it.
// - Friction: Bullet combines two bodies' friction by product (btManifoldResult), so the hand's
//   colliders carry scene.contact.friction and the object 1.0: the pair's friction is mu. The
//   table carries table_friction.
// - Shapes: boxes, cylinders, spheres as Bullet primitives (their margin lies inside the shape);
//   link meshes and object parts as btConvexHullShape of the exact vertices, with polyhedral
//   features so that face contacts are clipped into full manifolds (DynamicsOptions) and the
//   contact geometry is the exact hull; a margin of DynamicsOptions::margin (0.5 mm).
// - Hand self-collision is off; the palm collides with the object.
// - Damping: joint damping c_j = Joint::damping if positive, else DynamicsParams::joint_damping,
//   applied as a joint torque; Bullet's own link velocity damping is set to zero.
#include "dynamics/dynamic_grasp.h"

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/approach.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "graspsim's dynamics needs Bullet in double precision (pkg-config bullet-float64)"
#endif

namespace graspsim {
namespace {

// Collision filter groups.
constexpr int kHandGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kTableGroup = 1 << 8;
// btCollisionObject::getUserIndex2() tags.
constexpr int kHandTag = 1;
constexpr int kObjectTag = 2;
constexpr int kTableTag = 3;

constexpr double kMinMass = 1e-4;      // kg, floor for massless links (Featherstone needs mass)
constexpr double kMinInertia = 1e-10;  // kg m^2, floor for principal moments

btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 FromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform ToBt(const Pose& p) {
  const Mat3& r = p.linear();
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, ToBt(p.translation()));
}

Pose FromBt(const btTransform& t) {
  Pose p = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = b[i][j];
  p.translation() = FromBt(t.getOrigin());
  return p;
}

btQuaternion ToBtQuaternion(const Mat3& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// A body frame at the com with principal axes, and the principal moments.
struct PrincipalFrame {
  Pose pose{Pose::Identity()};  // in the frame the com and inertia were given in
  Vec3 moments{Vec3::Ones()};
};

// Diagonalizes `inertia` (about `com`); keeps the given axes when it is already diagonal, and
// makes the axes right-handed.
PrincipalFrame ComputePrincipalFrame(const Vec3& com, const Mat3& inertia) {
  PrincipalFrame frame;
  frame.pose.translation() = com;
  const Mat3 sym = 0.5 * (inertia + inertia.transpose());
  const double off = std::abs(sym(0, 1)) + std::abs(sym(0, 2)) + std::abs(sym(1, 2));
  if (off <= 1e-12 * std::max(sym.trace(), 1e-300)) {
    frame.moments = sym.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(sym);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    frame.pose.linear() = axes;
    frame.moments = eig.eigenvalues();
  }
  frame.moments = frame.moments.cwiseMax(kMinInertia);
  return frame;
}

// A convex hull shape of `points` (given in the body frame), with polyhedral features if asked.
std::unique_ptr<btConvexHullShape> MakeHull(const std::vector<Vec3>& points, double margin,
                                            bool polyhedral) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) hull->addPoint(ToBt(p), false);
  hull->recalcLocalAabb();
  hull->setMargin(margin);
  if (polyhedral) hull->initializePolyhedralFeatures();
  return hull;
}

double Clamp(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }

// Scales `v` down to length at most `limit`.
Vec3 ClampNorm(const Vec3& v, double limit) {
  const double n = v.norm();
  return n > limit && n > 0.0 ? Vec3(v * (limit / n)) : v;
}

bool AllFinite(const btTransform& t) {
  const btVector3& o = t.getOrigin();
  const btMatrix3x3& b = t.getBasis();
  bool ok = std::isfinite(o.x()) && std::isfinite(o.y()) && std::isfinite(o.z());
  for (int i = 0; i < 3; ++i) ok = ok && std::isfinite(b[i].x()) && std::isfinite(b[i].y()) && std::isfinite(b[i].z());
  return ok;
}

}  // namespace

bool DynamicsOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = "DynamicsOptions: " + what;
    return false;
  };
  if (!(gravity >= 0.0)) return fail("gravity must be >= 0");
  if (!(held_displacement > 0.0)) return fail("held_displacement must be > 0");
  if (!(held_rotation_deg > 0.0)) return fail("held_rotation_deg must be > 0");
  if (held_min_links < 0) return fail("held_min_links must be >= 0");
  if (!(eject_displacement > 0.0)) return fail("eject_displacement must be > 0");
  if (!(drop_displacement >= held_displacement)) return fail("drop_displacement must be >= held_displacement");
  if (!(max_penetration > 0.0)) return fail("max_penetration must be > 0");
  if (!(slip_window > 0.0)) return fail("slip_window must be > 0");
  if (!(contact_distance >= 0.0)) return fail("contact_distance must be >= 0");
  if (!(margin > 0.0 && margin < 0.01)) return fail("margin must be in (0, 0.01) m");
  if (!(support_travel > 0.0)) return fail("support_travel must be > 0");
  if (!(table_friction >= 0.0)) return fail("table_friction must be >= 0");
  if (!(solver_residual >= 0.0)) return fail("solver_residual must be >= 0");
  return true;
}

const char* VerdictName(DynamicResult::Verdict verdict) {
  switch (verdict) {
    case DynamicResult::Verdict::kHeld: return "held";
    case DynamicResult::Verdict::kDropped: return "dropped";
    case DynamicResult::Verdict::kEjected: return "ejected";
    case DynamicResult::Verdict::kSimError: return "sim_error";
    case DynamicResult::Verdict::kNoContact: return "no_contact";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Shapes and mass frames, built once per scene.

namespace {

struct SceneModel {
  struct LinkModel {
    PrincipalFrame frame;       // Bullet link frame in the Hand link frame
    double mass{kMinMass};
    btCollisionShape* shape{nullptr};  // null: the link does not collide
  };

  const Scene& scene;
  DynamicsOptions options;
  mutable btDefaultCollisionConfiguration collision_config;  // reused by every world

  std::vector<std::unique_ptr<btCollisionShape>> child_shapes;   // owned leaves
  std::vector<std::unique_ptr<btCompoundShape>> compounds;       // owned compounds
  std::vector<LinkModel> links;                                  // Hand order
  PrincipalFrame object_frame;                                   // in the object frame
  double object_mass{0.0};
  btCollisionShape* object_shape{nullptr};
  std::unique_ptr<btStaticPlaneShape> table_shape;

  SceneModel(const Scene& s, const DynamicsOptions& o) : scene(s), options(o) {
    BuildObject();
    BuildHand();
    table_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  }

  // The compound's only child when it sits at the body frame (a compound costs a level of
  // midphase per pair), else the compound.
  static btCollisionShape* Simplify(btCompoundShape* compound) {
    if (compound->getNumChildShapes() != 1) return compound;
    const btTransform& t = compound->getChildTransform(0);
    const Pose p = FromBt(t);
    if ((p.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() > 1e-12) return compound;
    return compound->getChildShape(0);
  }

  btCompoundShape* NewCompound() {
    compounds.push_back(std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true));
    compounds.back()->setMargin(options.margin);
    return compounds.back().get();
  }

  void BuildObject() {
    const SceneObject& obj = scene.object;
    const MassProperties& mp = obj.mass_properties;
    if (!(mp.mass > 0.0)) throw std::invalid_argument("SimulateGrasp: the object has no mass");
    object_mass = mp.mass;
    object_frame = ComputePrincipalFrame(mp.com, mp.inertia);
    const Pose to_body = object_frame.pose.inverse();
    btCompoundShape* compound = NewCompound();
    for (const MeshPart& part : obj.mesh.parts) {
      if (part.vertices.size() < 4) continue;
      std::vector<Vec3> points;
      points.reserve(part.vertices.size());
      for (const Vec3& v : part.vertices) points.push_back(to_body * v);
      auto hull = MakeHull(points, options.margin, options.polyhedral_contacts);
      compound->addChildShape(btTransform::getIdentity(), hull.get());
      child_shapes.push_back(std::move(hull));
    }
    if (compound->getNumChildShapes() == 0)
      throw std::invalid_argument("SimulateGrasp: the object mesh has no part with volume");
    object_shape = Simplify(compound);
  }

  std::unique_ptr<btCollisionShape> MakeLeaf(const Shape& shape, Pose* leaf_in_shape) {
    *leaf_in_shape = Pose::Identity();
    const double m = options.margin;
    switch (shape.type) {
      case Shape::Type::kBox: {
        auto box = std::make_unique<btBoxShape>(ToBt(0.5 * shape.box_size));
        box->setMargin(std::min(m, 0.25 * shape.box_size.minCoeff()));
        if (options.polyhedral_contacts) box->initializePolyhedralFeatures();
        return box;
      }
      case Shape::Type::kCylinder: {
        auto cyl = std::make_unique<btCylinderShapeZ>(
            btVector3(shape.radius, shape.radius, 0.5 * shape.length));
        cyl->setMargin(std::min(m, 0.25 * std::min(shape.radius, 0.5 * shape.length)));
        return cyl;
      }
      case Shape::Type::kSphere:
        return std::make_unique<btSphereShape>(shape.radius);
      case Shape::Type::kMesh: {
        std::vector<Vec3> points;
        for (const MeshPart& part : shape.mesh.parts)
          points.insert(points.end(), part.vertices.begin(), part.vertices.end());
        if (points.size() < 4) return nullptr;
        return MakeHull(points, m, options.polyhedral_contacts);
      }
    }
    return nullptr;
  }

  void BuildHand() {
    const Hand& hand = scene.hand;
    if (hand.links.empty()) throw std::invalid_argument("SimulateGrasp: the hand has no links");
    links.resize(hand.links.size());
    for (size_t i = 0; i < hand.links.size(); ++i) {
      const Link& link = hand.links[i];
      LinkModel& model = links[i];
      model.mass = std::max(link.mass, kMinMass);
      model.frame = ComputePrincipalFrame(link.com, link.mass > 0.0 ? link.inertia : Mat3(Mat3::Identity() * 1e-8));
      if (link.shapes.empty()) continue;
      btCompoundShape* compound = NewCompound();
      const Pose to_body = model.frame.pose.inverse();
      for (const Shape& shape : link.shapes) {
        Pose leaf_in_shape;
        std::unique_ptr<btCollisionShape> leaf;
        if (shape.type == Shape::Type::kMesh) {
          // Hull of each part, vertices taken to the body frame directly.
          for (const MeshPart& part : shape.mesh.parts) {
            std::vector<Vec3> points;
            for (const Vec3& v : part.vertices) points.push_back(to_body * (shape.origin * v));
            if (points.size() < 4) continue;
            auto hull = MakeHull(points, options.margin, options.polyhedral_contacts);
            compound->addChildShape(btTransform::getIdentity(), hull.get());
            child_shapes.push_back(std::move(hull));
          }
          continue;
        }
        leaf = MakeLeaf(shape, &leaf_in_shape);
        if (!leaf) continue;
        compound->addChildShape(ToBt(to_body * shape.origin * leaf_in_shape), leaf.get());
        child_shapes.push_back(std::move(leaf));
      }
      if (compound->getNumChildShapes() > 0) model.shape = Simplify(compound);
    }
  }

  // Joint damping (N m s / rad) of joint j.
  double Damping(int j) const {
    const double c = scene.hand.joints[j].damping;
    return c > 0.0 ? c : scene.dynamics.joint_damping;
  }
};

}  // namespace

struct GraspSimulator::Impl : SceneModel {
  using SceneModel::SceneModel;
};

// ---------------------------------------------------------------------------------------------
// One Bullet world: built fresh for every run over the shared shapes.

namespace {

class BulletWorld {
 public:
  BulletWorld(const SceneModel& model, const Pose& palm_in_object, const VecX& q,
              bool with_table)
      : model_(model),
        dispatcher_(&model.collision_config),
        world_(&dispatcher_, &broadphase_, &solver_, &model.collision_config) {
    const Scene& scene = model.scene;
    world_.setGravity(btVector3(0, 0, 0));
    btContactSolverInfo& info = world_.getSolverInfo();
    info.m_numIterations = std::max(1, scene.dynamics.solver_iterations);
    info.m_timeStep = scene.dynamics.timestep;
    info.m_leastSquaresResidualThreshold = model.options.solver_residual;
    palm_world_ = scene.object.pose * palm_in_object;
    BuildHand(q);
    BuildObject();
    if (with_table) BuildTable();
  }

  ~BulletWorld() {
    if (table_) world_.removeCollisionObject(table_.get());
    if (object_) world_.removeRigidBody(object_.get());
    for (auto& limit : limits_) world_.removeMultiBodyConstraint(limit.get());
    for (auto& col : colliders_) world_.removeCollisionObject(col.get());
    if (hand_) world_.removeMultiBody(hand_.get());
  }

  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  btMultiBodyDynamicsWorld& world() { return world_; }
  btMultiBody& hand() { return *hand_; }
  btRigidBody& object() { return *object_; }
  const Pose& palm_world() const { return palm_world_; }

  void SetGravity(double g) { world_.setGravity(btVector3(0, 0, -g)); }

  void RemoveTable() {
    if (!table_) return;
    world_.removeCollisionObject(table_.get());
    table_.reset();
  }

  // Object frame in the world.
  Pose ObjectWorld() const {
    return FromBt(object_->getCenterOfMassTransform()) * model_.object_frame.pose.inverse();
  }

  // Hand link frames in the world (Hand order).
  std::vector<Pose> LinkPosesWorld() const {
    const Hand& hand = model_.scene.hand;
    std::vector<Pose> poses(hand.links.size());
    poses[0] = palm_world_;
    for (int j = 0; j < hand.NumJoints(); ++j) {
      const int c = hand.joints[j].child_link;
      poses[c] = FromBt(hand_->getLink(j).m_cachedWorldTransform) * model_.links[c].frame.pose.inverse();
    }
    return poses;
  }

  // Scans the hand-object contact manifolds: the deepest penetration, and which hand links
  // have a contact closer than `touch_distance`.
  double ScanContacts(double touch_distance, std::vector<char>* touching) {
    touching->assign(model_.scene.hand.links.size(), 0);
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

 private:
  void SetupCollider(btMultiBodyLinkCollider* col, btCollisionShape* shape, int hand_link) {
    col->setCollisionShape(shape);
    col->setFriction(model_.scene.contact.friction);
    col->setRestitution(0.0);
    col->setRollingFriction(0.0);
    col->setSpinningFriction(0.0);
    col->setUserIndex(hand_link);
    col->setUserIndex2(kHandTag);
    col->setActivationState(DISABLE_DEACTIVATION);
  }

  void BuildHand(const VecX& q) {
    const Hand& hand = model_.scene.hand;
    const int n = hand.NumJoints();
    const auto& links = model_.links;
    const SceneModel::LinkModel& palm = links[0];
    hand_ = std::make_unique<btMultiBody>(n, palm.mass, ToBt(palm.frame.moments),
                                          /*fixedBase=*/true, /*canSleep=*/false);
    hand_->setBaseWorldTransform(ToBt(palm_world_ * palm.frame.pose));
    for (int j = 0; j < n; ++j) {
      const Joint& jt = hand.joints[j];
      const SceneModel::LinkModel& parent = links[jt.parent_link];
      const SceneModel::LinkModel& child = links[jt.child_link];
      const int parent_index = hand.links[jt.parent_link].parent_joint;  // -1 for the palm
      const Mat3& rp = parent.frame.pose.linear();
      const Mat3& rc = child.frame.pose.linear();
      // Child body orientation in the parent body frame at q = 0; Bullet wants its inverse.
      const Mat3 child_in_parent = rp.transpose() * jt.origin.linear() * rc;
      const Vec3 pivot_from_parent_com = rp.transpose() * (jt.origin.translation() - parent.frame.pose.translation());
      const Vec3 child_com_from_pivot = rc.transpose() * child.frame.pose.translation();
      const Vec3 axis = rc.transpose() * jt.axis.normalized();
      hand_->setupRevolute(j, child.mass, ToBt(child.frame.moments), parent_index,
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
      col->setWorldTransform(ToBt(palm_world_ * palm.frame.pose));
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world_.addCollisionObject(col, kHandGroup, kObjectGroup);
      hand_->setBaseCollider(col);
    }
    for (int j = 0; j < n; ++j) {
      const int c = hand.joints[j].child_link;
      if (!links[c].shape) continue;
      colliders_.push_back(std::make_unique<btMultiBodyLinkCollider>(hand_.get(), j));
      btMultiBodyLinkCollider* col = colliders_.back().get();
      SetupCollider(col, links[c].shape, c);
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

  void BuildObject() {
    const Pose body_world = model_.scene.object.pose * model_.object_frame.pose;
    btRigidBody::btRigidBodyConstructionInfo ci(model_.object_mass, nullptr, model_.object_shape,
                                                ToBt(model_.object_frame.moments));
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
    object_->setUserIndex(-1);
    object_->setUserIndex2(kObjectTag);
    world_.addRigidBody(object_.get(), kObjectGroup, kHandGroup | kTableGroup);
  }

  void BuildTable() {
    // Plane at the object's lowest point, lowered by the hull margin (which the plane contact
    // counts) so that the object rests on it without a start-up push.
    double z0 = std::numeric_limits<double>::infinity();
    for (const MeshPart& part : model_.scene.object.mesh.parts)
      for (const Vec3& v : part.vertices) z0 = std::min(z0, (model_.scene.object.pose * v).z());
    table_ = std::make_unique<btCollisionObject>();
    table_->setCollisionShape(model_.table_shape.get());
    table_->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, z0 - model_.options.margin)));
    table_->setFriction(model_.options.table_friction);
    table_->setRestitution(0.0);
    table_->setUserIndex2(kTableTag);
    world_.addCollisionObject(table_.get(), kTableGroup, kObjectGroup);
  }

  const SceneModel& model_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_;
  Pose palm_world_{Pose::Identity()};
  std::unique_ptr<btMultiBody> hand_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::unique_ptr<btRigidBody> object_;
  std::unique_ptr<btCollisionObject> table_;
};

// The virtual support: a spring-damper toward the start pose whose force is clamped to
// `max_force` and torque to `max_torque`.
struct VirtualSupport {
  Vec3 start_com{Vec3::Zero()};
  Mat3 start_rotation{Mat3::Identity()};
  double k_lin{0.0}, c_lin{0.0}, k_rot{0.0};
  Vec3 sqrt_moments{Vec3::Zero()};
  double max_force{0.0}, max_torque{0.0};

  void Apply(btRigidBody* body) const {
    const btTransform t = body->getCenterOfMassTransform();
    const Vec3 x = FromBt(t.getOrigin());
    const Vec3 v = FromBt(body->getLinearVelocity());
    const Vec3 w = FromBt(body->getAngularVelocity());
    const Mat3 r = FromBt(t).linear();
    const Vec3 force = ClampNorm(-k_lin * (x - start_com) - c_lin * v, max_force);
    const Eigen::AngleAxisd err(r * start_rotation.transpose());
    // Damping matrix 2 sqrt(k I): every principal axis critically damped.
    const Vec3 w_body = r.transpose() * w;
    const Vec3 damp = r * (2.0 * std::sqrt(k_rot) * sqrt_moments.cwiseProduct(w_body));
    const Vec3 torque = ClampNorm(-k_rot * err.angle() * err.axis() - damp, max_torque);
    body->applyCentralForce(ToBt(force));
    body->applyTorque(ToBt(torque));
  }
};

// The support at the object's start pose: force clamp unbalanced_threshold, torque clamp
// threshold * rho, the clamp reached at support_travel (and support_travel of arc at rho). The
// stiffness is capped so that the explicit spring-damper stays well inside its stability limit
// (omega dt <= 0.5 on every axis); every principal axis is critically damped.
VirtualSupport MakeVirtualSupport(const SceneModel& model, const btRigidBody& body, double dt) {
  const Scene& scene = model.scene;
  VirtualSupport support;
  const btTransform t = body.getCenterOfMassTransform();
  support.start_com = FromBt(t.getOrigin());
  support.start_rotation = FromBt(t).linear();
  support.max_force = scene.quasistatic.unbalanced_threshold;
  support.max_torque = scene.quasistatic.unbalanced_threshold * scene.object.rho;
  const double cap = 0.25 / (dt * dt);
  const Vec3& moments = model.object_frame.moments;
  const double travel = model.options.support_travel;
  support.k_lin = std::min(support.max_force / travel, cap * model.object_mass);
  support.c_lin = 2.0 * std::sqrt(support.k_lin * model.object_mass);
  const double rho = std::max(scene.object.rho, 1e-3);
  support.k_rot = std::min(support.max_torque / (travel / rho), cap * moments.minCoeff());
  support.sqrt_moments = moments.cwiseSqrt();
  return support;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

GraspSimulator::GraspSimulator(const Scene& scene, const DynamicsOptions& options)
    : options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!(scene.dynamics.timestep > 0.0)) throw std::invalid_argument("SimulateGrasp: dynamics.timestep must be > 0");
  impl_ = std::make_unique<Impl>(scene, options);
}

GraspSimulator::~GraspSimulator() = default;

DynamicsWorldInfo GraspSimulator::Inspect(const Pose& palm_in_object, const VecX& q) {
  BulletWorld bw(*impl_, palm_in_object, q, /*with_table=*/false);
  DynamicsWorldInfo info;
  const btRigidBody& body = bw.object();
  info.object_mass = body.getMass();
  const btVector3 inv = body.getInvInertiaDiagLocal();
  info.object_inertia = Vec3(1.0 / inv.x(), 1.0 / inv.y(), 1.0 / inv.z());
  info.object_body_in_object = impl_->scene.object.pose.inverse() * FromBt(body.getCenterOfMassTransform());
  const Pose world_to_object = impl_->scene.object.pose.inverse();
  for (const Pose& p : bw.LinkPosesWorld()) info.link_poses.push_back(world_to_object * p);
  const int n = impl_->scene.hand.NumJoints();
  info.link_masses.assign(impl_->scene.hand.links.size(), 0.0);
  info.link_masses[0] = bw.hand().getBaseMass();
  info.q.resize(n);
  for (int j = 0; j < n; ++j) {
    info.q[j] = bw.hand().getJointPos(j);
    info.link_masses[impl_->scene.hand.joints[j].child_link] = bw.hand().getLinkMass(j);
  }
  return info;
}

DynamicResult GraspSimulator::Simulate(const Pose& palm_in_object) {
  using Verdict = DynamicResult::Verdict;
  const auto wall_start = std::chrono::steady_clock::now();
  const Scene& scene = impl_->scene;
  const Hand& hand = scene.hand;
  const DynamicsParams& dp = scene.dynamics;
  const DynamicsOptions& opt = options_;
  const int n = hand.NumJoints();
  const double dt = dp.timestep;
  const double tendon = scene.quasistatic.tendon_force;
  const bool table = dp.support == Support::kTable;

  BulletWorld bw(*impl_, palm_in_object, hand.RestPosture(), table);
  btRigidBody& body = bw.object();
  btMultiBody& mb = bw.hand();
  const Pose palm_inv = bw.palm_world().inverse();

  VirtualSupport support;
  if (table) bw.SetGravity(opt.gravity);
  else support = MakeVirtualSupport(*impl_, body, dt);

  const int close_steps = std::max(0, static_cast<int>(std::lround(dp.close_time / dt)));
  const int hold_steps = std::max(0, static_cast<int>(std::lround(dp.hold_time / dt)));
  std::vector<Vec3> com_track;  // object com in the palm frame after each step
  com_track.reserve(close_steps + hold_steps + 1);
  auto com_in_palm = [&]() { return Vec3(palm_inv * FromBt(body.getCenterOfMassPosition())); };
  auto object_in_palm = [&]() { return Pose(palm_inv * bw.ObjectWorld()); };

  DynamicResult result;
  std::vector<char> touching;
  const Vec3 com0 = com_in_palm();
  Pose hold_start_pose = object_in_palm();
  Vec3 hold_start_com = com0;
  int hold_start_step = 0;
  bool done = false;
  VecX q(n), qd(n);

  auto finish = [&](Verdict v, const std::string& message) {
    result.verdict = v;
    result.message = message;
    done = true;
  };

  const int total_steps = close_steps + hold_steps;
  for (int step = 0; step < total_steps && !done; ++step) {
    const bool closing = step < close_steps;
    if (step == close_steps) {
      // Hold: support off, gravity on.
      bw.RemoveTable();
      bw.SetGravity(opt.gravity);
      hold_start_pose = object_in_palm();
      hold_start_com = com_in_palm();
      hold_start_step = step;
    }
    const double t = step * dt;
    const double alpha = dp.close_time > 0.0 ? tendon * Clamp(t / dp.close_time, 0.0, 1.0) : tendon;
    for (int j = 0; j < n; ++j) {
      q[j] = mb.getJointPos(j);
      qd[j] = mb.getJointVel(j);
    }
    const VecX tau = hand.ActuationTorque(alpha, q);  // r alpha - k (q - theta0)
    for (int j = 0; j < n; ++j) mb.addJointTorque(j, tau[j] - impl_->Damping(j) * qd[j]);
    if (closing && !table) support.Apply(&body);

    bw.world().stepSimulation(dt, 0, dt);
    result.steps = step + 1;

    if (!AllFinite(body.getCenterOfMassTransform())) {
      finish(Verdict::kSimError, "non-finite object state");
      break;
    }
    const double pen = bw.ScanContacts(opt.contact_distance, &touching);
    result.max_penetration = std::max(result.max_penetration, pen);
    if (pen > opt.max_penetration) {
      std::ostringstream msg;
      msg << "penetration " << pen * 1e3 << " mm at t = " << (step + 1) * dt << " s";
      finish(Verdict::kSimError, msg.str());
      break;
    }
    const Vec3 c = com_in_palm();
    com_track.push_back(c);
    if (closing) {
      const double moved = (c - com0).norm();
      if (moved > opt.eject_displacement && result.close_displacement <= opt.eject_displacement) {
        std::ostringstream msg;
        msg << "pushed " << moved * 1e3 << " mm while closing (t = " << (step + 1) * dt << " s)";
        result.message = msg.str();
        if (opt.early_exit) finish(Verdict::kEjected, msg.str());
      }
      result.close_displacement = std::max(result.close_displacement, moved);
    } else if (opt.early_exit && (c - hold_start_com).norm() > opt.drop_displacement) {
      finish(Verdict::kDropped, "fell out of the hand during the hold");
    }
  }
  for (int j = 0; j < n; ++j) q[j] = mb.getJointPos(j);
  for (int j = 0; j < n && result.verdict != Verdict::kSimError; ++j)
    if (!std::isfinite(q[j])) finish(Verdict::kSimError, "non-finite joint state");

  // Final figures.
  result.final_q = q;
  result.final_object_in_palm = object_in_palm();
  bw.ScanContacts(opt.contact_distance, &touching);
  for (size_t l = 0; l < touching.size(); ++l)
    if (touching[l]) result.touching_links.push_back(static_cast<int>(l));
  result.links_touching = static_cast<int>(result.touching_links.size());
  if (!com_track.empty()) {
    const int last = static_cast<int>(com_track.size()) - 1;
    const int window = std::max(1, static_cast<int>(std::lround(opt.slip_window / dt)));
    const int first = std::max(std::max(0, hold_start_step - 1), last - window);
    if (last > first) result.slip_speed = (com_track[last] - com_track[first]).norm() / ((last - first) * dt);
    if (result.steps > close_steps) {
      result.displacement = (com_track[last] - hold_start_com).norm();
      const Mat3 drot = hold_start_pose.linear().transpose() * result.final_object_in_palm.linear();
      result.rotation_deg = Rad2Deg(Eigen::AngleAxisd(drot).angle());
    }
  }

  if (!done) {
    if (result.close_displacement > opt.eject_displacement) {
      finish(Verdict::kEjected, result.message);
    } else {
      std::ostringstream msg;
      msg << "moved " << result.displacement * 1e3 << " mm, " << result.rotation_deg << " deg; "
          << result.links_touching << " links touching; slip " << result.slip_speed * 1e3 << " mm/s";
      const bool held = result.displacement < opt.held_displacement &&
                        result.rotation_deg < opt.held_rotation_deg &&
                        result.links_touching >= opt.held_min_links;
      finish(held ? Verdict::kHeld : Verdict::kDropped, msg.str());
    }
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

DynamicResult GraspSimulator::SimulateCandidate(const Candidate& candidate, CollisionWorld* collision) {
  std::unique_ptr<CollisionWorld> own;
  if (!collision) {
    own = std::make_unique<CollisionWorld>(impl_->scene);
    collision = own.get();
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const double gap = options_.approach_gap >= 0.0 ? options_.approach_gap
                                                  : ApproachGap(impl_->scene);
  const ApproachResult approach = Approach(impl_->scene, candidate, collision, gap);
  if (!approach.contact) {
    DynamicResult result;
    result.verdict = DynamicResult::Verdict::kNoContact;
    result.message = "the hand touches nothing along the approach";
    result.final_q = impl_->scene.hand.RestPosture();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result;
  }
  return Simulate(approach.palm);
}

DynamicResult SimulateGrasp(const Scene& scene, const Pose& palm_in_object, const DynamicsOptions& options) {
  GraspSimulator sim(scene, options);
  return sim.Simulate(palm_in_object);
}

DynamicResult SimulateCandidate(const Scene& scene, const Candidate& candidate, CollisionWorld* collision,
                                const DynamicsOptions& options) {
  GraspSimulator sim(scene, options);
  return sim.SimulateCandidate(candidate, collision);
}

}  // namespace graspsim
