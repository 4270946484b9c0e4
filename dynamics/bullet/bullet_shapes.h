// The Bullet adapter's shapes of one scene (internal to dynamics: Bullet types), built from the
// scene's engine-neutral geometry (core/geometry.h) once per scene and dynamics shape settings,
// kept with that geometry and shared read-only by the Bullet worlds of every thread:
// every body's shapes in its principal body frame (Bullet wants the body frame at the com with a
// diagonal inertia), primitives with their margin inside the shape, link meshes and object
// pieces as hulls of the exact vertices carrying DynamicsOptions::dynamics_margin, with
// polyhedral features (DynamicsOptions::polyhedral_contacts) so that face contacts are clipped
// into full manifolds; and the table plane.
#pragma once

#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>

#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/hand.h"
#include "dynamics/bullet/separation.h"
#include "dynamics/dynamics_options.h"

namespace graspsim::internal {

// A rigid body's collision shape in its principal body frame.
struct BulletBody {
  PrincipalFrame frame;              // body frame in the link (or object) frame
  btCollisionShape* shape{nullptr};  // null: the body does not collide
};

class BulletShapes final : public EngineShapes {
 public:
  // The shapes of `geometry`'s scene with `options`' margin and contact clipping, built on the
  // first call for those settings (the object's pieces too, see SceneGeometry::object_pieces,
  // and what it throws), the same object after.
  static const BulletShapes& Of(const SceneGeometry& geometry, const DynamicsOptions& options);

  BulletShapes(const SceneGeometry& geometry, double margin, bool polyhedral);
  ~BulletShapes() override;
  BulletShapes(const BulletShapes&) = delete;
  BulletShapes& operator=(const BulletShapes&) = delete;

  const BulletBody& link_body(int link) const { return link_bodies_[link]; }
  const BulletBody& object_body() const { return object_body_; }
  const btStaticPlaneShape* table_shape() const { return table_shape_.get(); }
  double margin() const { return margin_; }  // m, the hulls' collision margin

 private:
  void BuildHand(const SceneGeometry& geometry);
  void BuildObject(const SceneGeometry& geometry);
  btCompoundShape* NewCompound();
  std::unique_ptr<btCollisionShape> MakeLeaf(const Shape& shape) const;
  // A hull of `points` with its vertex box kept with it (separation.h's HullBoundsOf).
  std::unique_ptr<btConvexHullShape> MakeHull(const std::vector<Vec3>& points);

  double margin_;
  bool polyhedral_;
  std::vector<std::unique_ptr<btCollisionShape>> leaves_;
  std::vector<std::unique_ptr<btCompoundShape>> compounds_;
  std::vector<std::unique_ptr<HullBounds>> hull_bounds_;  // one per hull, its user pointer
  std::vector<BulletBody> link_bodies_;  // Hand order
  BulletBody object_body_;
  std::unique_ptr<btStaticPlaneShape> table_shape_;
};

}  // namespace graspsim::internal
