// Core's Bullet adapter (internal: not a public header; used by core and dynamics only). Owns
// the Bullet shapes of one scene in both roles of core/geometry.h, built once, read-only after.
#pragma once

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <LinearMath/btTransform.h>

#include <memory>
#include <mutex>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"
#include "core/types.h"

namespace graspsim {
namespace internal {

btVector3 ToBt(const Vec3& v);
Vec3 FromBt(const btVector3& v);
btTransform ToBt(const Pose& p);
Pose FromBt(const btTransform& t);
btQuaternion ToBtQuaternion(const Mat3& r);

// A body frame at the com with principal axes, and the principal moments.
struct PrincipalFrame {
  Pose pose{Pose::Identity()};  // in the frame the com and inertia were given in
  Vec3 moments{Vec3::Ones()};   // kg m^2
};

constexpr double kMinInertia = 1e-10;  // kg m^2, floor for principal moments

// Diagonalizes `inertia` (about `com`); keeps the given axes when it is already diagonal and
// makes the axes right-handed; moments floored at kMinInertia.
PrincipalFrame ComputePrincipalFrame(const Vec3& com, const Mat3& inertia);

// Proximity role: one convex shape of a link (margin 0), posed per query.
struct ProximityShape {
  int link{-1};
  Pose origin{Pose::Identity()};  // shape frame in the link frame
  std::unique_ptr<btConvexShape> shape;
  // For contact patches (shape frame): a box's corners, a hull's vertices, a cylinder's rim
  // points; a cylinder's radius and half length (0 for the other shapes); a sphere has none.
  std::vector<Vec3> corners;
  double cylinder_radius{0.0};
  double cylinder_half_length{0.0};
};

// Proximity role: one convex object part (its hull, margin 0), object frame.
struct ProximityPart {
  std::unique_ptr<btConvexHullShape> shape;
  btVector3 aabb_min, aabb_max;  // object frame
  std::vector<Vec3> vertices;    // object frame, for contact patches
};

class SurfaceProximity;  // core/internal/surface_proximity.h

// Dynamics role: a rigid body's collision shape in its principal body frame.
struct DynamicsBody {
  PrincipalFrame frame;               // body frame in the link (or object) frame
  btCollisionShape* shape{nullptr};   // null: the body does not collide
};

}  // namespace internal

class SceneGeometry {
 public:
  SceneGeometry(const Scene& scene, const GeometryOptions& options);
  ~SceneGeometry();
  SceneGeometry(const SceneGeometry&) = delete;
  SceneGeometry& operator=(const SceneGeometry&) = delete;

  const Scene& scene() const { return scene_; }
  const GeometryOptions& options() const { return options_; }

  // Proximity role.
  const std::vector<internal::ProximityShape>& link_shapes() const { return link_shapes_; }
  const std::vector<int>& shapes_of_link(int link) const { return shapes_of_link_[link]; }
  const std::vector<internal::ProximityPart>& parts() const { return parts_; }
  // The object as one surface (exact distances through a BVH); null for convex-part objects,
  // whose parts() are queried instead.
  const internal::SurfaceProximity* surface() const { return surface_.get(); }

  // Dynamics role.
  const internal::DynamicsBody& link_body(int link) const { return link_bodies_[link]; }
  // The object's body, built on first use (a surface object's decomposition can take seconds);
  // thread-safe. Throws what BuildDynamicsObject throws, on every call until one succeeds.
  const internal::DynamicsBody& object_body() const;
  const btStaticPlaneShape* table_shape() const { return table_shape_.get(); }
  // A surface object's convex decomposition (built with the object's body); null for convex parts.
  const Decomposition* decomposition() const;

 private:
  void BuildProximity();
  void BuildDynamicsObject() const;  // the object's body and decomposition, once (mutable members)
  void BuildDynamicsHand();
  btCompoundShape* NewCompound();
  std::unique_ptr<btCollisionShape> MakeDynamicsLeaf(const Shape& shape);
  std::unique_ptr<btConvexHullShape> MakeDynamicsHull(const std::vector<Vec3>& points) const;

  const Scene& scene_;
  GeometryOptions options_;
  std::vector<internal::ProximityShape> link_shapes_;
  std::vector<std::vector<int>> shapes_of_link_;
  std::vector<internal::ProximityPart> parts_;
  std::unique_ptr<internal::SurfaceProximity> surface_;
  std::vector<std::unique_ptr<btCollisionShape>> dynamics_leaves_;
  std::vector<std::unique_ptr<btCompoundShape>> dynamics_compounds_;
  std::vector<internal::DynamicsBody> link_bodies_;  // Hand order
  std::unique_ptr<btStaticPlaneShape> table_shape_;
  // Built under object_once_ by object_body(), then read-only.
  mutable std::once_flag object_once_;
  mutable internal::DynamicsBody object_body_;
  mutable std::unique_ptr<Decomposition> decomposition_;
  mutable std::vector<std::unique_ptr<btCollisionShape>> object_leaves_;
  mutable std::unique_ptr<btCompoundShape> object_compound_;
};

}  // namespace graspsim
