// The scene's proximity shapes in Bullet, built once (core/geometry.h): boxes, cylinders and
// spheres as Bullet primitives with no margin (a sphere is all margin), link meshes and object
// parts as the convex hulls of their vertices, one per part; a surface object through FCL
// (surface_proximity.h).
#include "core/internal/proximity_geometry.h"

#include "core/internal/surface_proximity.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>
#include <cmath>

namespace graspsim::internal {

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

namespace {

// The convex hull of `vertices` as a margin-free shape (exact distances).
std::unique_ptr<btConvexHullShape> ProximityHull(const std::vector<Vec3>& vertices) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec3& v : vertices) hull->addPoint(ToBt(v), false);
  hull->recalcLocalAabb();
  hull->setMargin(0.0);
  return hull;
}

std::unique_ptr<btConvexShape> ProximityPrimitive(const Shape& s) {
  std::unique_ptr<btConvexShape> shape;
  switch (s.type) {
    case Shape::Type::kBox: shape = std::make_unique<btBoxShape>(ToBt(0.5 * s.box_size)); break;
    case Shape::Type::kCylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
      break;
    case Shape::Type::kSphere: return std::make_unique<btSphereShape>(s.radius);
    case Shape::Type::kMesh: return nullptr;
  }
  shape->setMargin(0.0);
  return shape;
}

// Points of a primitive link shape for contact patches (shape frame): a box's 8 corners, 16
// points on each cylinder rim; a sphere touches at one point and has none.
void SetPatchPoints(const Shape& s, ProximityShape* out) {
  switch (s.type) {
    case Shape::Type::kBox:
      for (int i = 0; i < 8; ++i)
        out->corners.emplace_back((i & 1 ? 0.5 : -0.5) * s.box_size.x(), (i & 2 ? 0.5 : -0.5) * s.box_size.y(),
                                  (i & 4 ? 0.5 : -0.5) * s.box_size.z());
      break;
    case Shape::Type::kCylinder:
      out->cylinder_radius = s.radius;
      out->cylinder_half_length = 0.5 * s.length;
      for (int k = 0; k < 16; ++k)
        for (double z : {-0.5 * s.length, 0.5 * s.length})
          out->corners.emplace_back(s.radius * std::cos(k * kPi / 8), s.radius * std::sin(k * kPi / 8), z);
      break;
    case Shape::Type::kSphere:
    case Shape::Type::kMesh: break;
  }
}

}  // namespace

ProximityGeometry::ProximityGeometry(const Scene& scene) {
  const Hand& hand = scene.hand;
  shapes_of_link_.resize(hand.links.size());
  for (int l = 0; l < hand.NumLinks(); ++l) {
    for (const Shape& s : hand.links[l].shapes) {
      if (s.type == Shape::Type::kMesh) {
        // A link mesh is used through its convex hull, one hull per part.
        for (const MeshPart& part : s.mesh.parts) {
          shapes_of_link_[l].push_back(static_cast<int>(link_shapes_.size()));
          ProximityShape shape;
          shape.link = l;
          shape.origin = s.origin;
          shape.shape = ProximityHull(part.vertices);
          shape.corners = part.vertices;
          link_shapes_.push_back(std::move(shape));
        }
        continue;
      }
      shapes_of_link_[l].push_back(static_cast<int>(link_shapes_.size()));
      ProximityShape shape;
      shape.link = l;
      shape.origin = s.origin;
      shape.shape = ProximityPrimitive(s);
      SetPatchPoints(s, &shape);
      link_shapes_.push_back(std::move(shape));
    }
  }
  if (!scene.object.convex_parts) {
    // One surface: every link shape against the surface's BVH.
    std::vector<const Shape*> shapes;
    std::vector<int> mesh_parts;
    for (int l = 0; l < hand.NumLinks(); ++l)
      for (const Shape& s : hand.links[l].shapes) {
        if (s.type != Shape::Type::kMesh) {
          shapes.push_back(&s);
          mesh_parts.push_back(-1);
          continue;
        }
        for (size_t k = 0; k < s.mesh.parts.size(); ++k) {
          shapes.push_back(&s);
          mesh_parts.push_back(static_cast<int>(k));
        }
      }
    surface_ = std::make_unique<SurfaceProximity>(scene.object.surface, shapes, mesh_parts);
    return;
  }
  for (const MeshPart& part : scene.object.mesh.parts) {
    ProximityPart p;
    p.shape = ProximityHull(part.vertices);
    p.vertices = part.vertices;
    btTransform id;
    id.setIdentity();
    p.shape->getAabb(id, p.aabb_min, p.aabb_max);
    parts_.push_back(std::move(p));
  }
}

ProximityGeometry::~ProximityGeometry() = default;

}  // namespace graspsim::internal
