// Core's Bullet adapter (internal to core: no other library includes it): the proximity shapes
// of one scene (core/geometry.h), built once with the scene's geometry, read-only after.
#pragma once

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

#include <memory>
#include <vector>

#include "core/scene.h"
#include "core/types.h"

namespace graspsim::internal {

btVector3 ToBt(const Vec3& v);
Vec3 FromBt(const btVector3& v);
btTransform ToBt(const Pose& p);
Pose FromBt(const btTransform& t);

// One convex shape of a link (margin 0), posed per query.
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

// One convex object part (its hull, margin 0), object frame.
struct ProximityPart {
  std::unique_ptr<btConvexHullShape> shape;
  btVector3 aabb_min, aabb_max;  // object frame
  std::vector<Vec3> vertices;    // object frame, for contact patches
};

class SurfaceProximity;  // core/internal/surface_proximity.h

class ProximityGeometry {
 public:
  explicit ProximityGeometry(const Scene& scene);
  ~ProximityGeometry();
  ProximityGeometry(const ProximityGeometry&) = delete;
  ProximityGeometry& operator=(const ProximityGeometry&) = delete;

  const std::vector<ProximityShape>& link_shapes() const { return link_shapes_; }
  const std::vector<int>& shapes_of_link(int link) const { return shapes_of_link_[link]; }
  const std::vector<ProximityPart>& parts() const { return parts_; }
  // The object as one surface (exact distances through a BVH); null for convex-part objects,
  // whose parts() are queried instead.
  const SurfaceProximity* surface() const { return surface_.get(); }

 private:
  std::vector<ProximityShape> link_shapes_;
  std::vector<std::vector<int>> shapes_of_link_;
  std::vector<ProximityPart> parts_;
  std::unique_ptr<SurfaceProximity> surface_;
};

}  // namespace graspsim::internal
