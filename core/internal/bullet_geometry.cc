// The scene's Bullet shapes, built once (see core/geometry.h for the two roles).
//
// Proximity: boxes, cylinders and spheres as Bullet primitives with no margin (a sphere is all
// margin), link meshes and object parts as the convex hulls of their vertices, one per part.
// Dynamics: every body's shapes expressed in its principal body frame (Bullet wants the body
// frame at the com with a diagonal inertia); primitives keep their margin inside the shape,
// hulls of the exact vertices carry GeometryOptions::dynamics_margin, with polyhedral features
// so that face contacts are clipped into full manifolds.
#include "core/internal/bullet_geometry.h"

#include "core/internal/surface_proximity.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspsim {
namespace internal {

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

// The compound's only child when it sits at the body frame (a compound costs a level of
// midphase per pair), else the compound.
btCollisionShape* Simplify(btCompoundShape* compound) {
  if (compound->getNumChildShapes() != 1) return compound;
  const Pose p = FromBt(compound->getChildTransform(0));
  if ((p.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() > 1e-12) return compound;
  return compound->getChildShape(0);
}

}  // namespace
}  // namespace internal

using namespace internal;

bool GeometryOptions::IsValid(std::string* error) const {
  if (!(dynamics_margin > 0.0 && dynamics_margin < 0.01)) {
    if (error) *error = "GeometryOptions: dynamics_margin must be in (0, 0.01) m";
    return false;
  }
  return true;
}

SceneGeometry::SceneGeometry(const Scene& scene, const GeometryOptions& options)
    : scene_(scene), options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (!(scene.object.mass_properties.mass > 0.0)) throw std::invalid_argument("SceneGeometry: the object has no mass");
  BuildProximity();
  BuildDynamicsHand();
  table_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
}

SceneGeometry::~SceneGeometry() = default;

void SceneGeometry::BuildProximity() {
  const Hand& hand = scene_.hand;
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
  if (!scene_.object.convex_parts) {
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
    surface_ = std::make_unique<SurfaceProximity>(scene_.object.surface, shapes, mesh_parts);
    return;
  }
  for (const MeshPart& part : scene_.object.mesh.parts) {
    ProximityPart p;
    p.shape = ProximityHull(part.vertices);
    p.vertices = part.vertices;
    btTransform id;
    id.setIdentity();
    p.shape->getAabb(id, p.aabb_min, p.aabb_max);
    parts_.push_back(std::move(p));
  }
}

btCompoundShape* SceneGeometry::NewCompound() {
  dynamics_compounds_.push_back(std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true));
  dynamics_compounds_.back()->setMargin(options_.dynamics_margin);
  return dynamics_compounds_.back().get();
}

std::unique_ptr<btConvexHullShape> SceneGeometry::MakeDynamicsHull(const std::vector<Vec3>& points) const {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) hull->addPoint(ToBt(p), false);
  hull->recalcLocalAabb();
  hull->setMargin(options_.dynamics_margin);
  if (options_.polyhedral_contacts) hull->initializePolyhedralFeatures();
  return hull;
}

std::unique_ptr<btCollisionShape> SceneGeometry::MakeDynamicsLeaf(const Shape& shape) {
  const double m = options_.dynamics_margin;
  switch (shape.type) {
    case Shape::Type::kBox: {
      auto box = std::make_unique<btBoxShape>(ToBt(0.5 * shape.box_size));
      box->setMargin(std::min(m, 0.25 * shape.box_size.minCoeff()));
      if (options_.polyhedral_contacts) box->initializePolyhedralFeatures();
      return box;
    }
    case Shape::Type::kCylinder: {
      auto cyl = std::make_unique<btCylinderShapeZ>(btVector3(shape.radius, shape.radius, 0.5 * shape.length));
      cyl->setMargin(std::min(m, 0.25 * std::min(shape.radius, 0.5 * shape.length)));
      return cyl;
    }
    case Shape::Type::kSphere: return std::make_unique<btSphereShape>(shape.radius);
    case Shape::Type::kMesh: return nullptr;
  }
  return nullptr;
}

const internal::DynamicsBody& SceneGeometry::object_body() const {
  std::call_once(object_once_, [this] { BuildDynamicsObject(); });
  return object_body_;
}

const Decomposition* SceneGeometry::decomposition() const {
  object_body();
  return decomposition_.get();
}

void SceneGeometry::BuildDynamicsObject() const {
  const SceneObject& obj = scene_.object;
  const MassProperties& mp = obj.mass_properties;
  // Everything is built into locals first: a throw leaves the members untouched for a retry.
  internal::DynamicsBody body;
  body.frame = ComputePrincipalFrame(mp.com, mp.inertia);
  const Pose to_body = body.frame.pose.inverse();
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true);
  compound->setMargin(options_.dynamics_margin);
  std::unique_ptr<Decomposition> decomposition;
  const std::vector<MeshPart>* parts = &obj.mesh.parts;
  if (!obj.convex_parts) {
    // One surface: its convex decomposition is the body (the scene's options; cached on disk when asked).
    DecompositionOptions decomposition_options = obj.decomposition;
    decomposition_options.cache_dir = options_.decomposition_cache_dir;
    decomposition = std::make_unique<Decomposition>(DecomposeConvex(obj.surface, decomposition_options, obj.mesh_path));
    parts = &decomposition->hulls;
  }
  std::vector<std::unique_ptr<btCollisionShape>> leaves;
  for (const MeshPart& part : *parts) {
    if (part.vertices.size() < 4) continue;
    std::vector<Vec3> points;
    points.reserve(part.vertices.size());
    for (const Vec3& v : part.vertices) points.push_back(to_body * v);
    auto hull = MakeDynamicsHull(points);
    compound->addChildShape(btTransform::getIdentity(), hull.get());
    leaves.push_back(std::move(hull));
  }
  if (compound->getNumChildShapes() == 0)
    throw std::invalid_argument("SceneGeometry: the object mesh has no part with volume");
  body.shape = Simplify(compound.get());
  object_body_ = body;
  decomposition_ = std::move(decomposition);
  object_leaves_ = std::move(leaves);
  object_compound_ = std::move(compound);
}

void SceneGeometry::BuildDynamicsHand() {
  const Hand& hand = scene_.hand;
  if (hand.links.empty()) throw std::invalid_argument("SceneGeometry: the hand has no links");
  link_bodies_.resize(hand.links.size());
  for (size_t i = 0; i < hand.links.size(); ++i) {
    const Link& link = hand.links[i];
    DynamicsBody& body = link_bodies_[i];
    body.frame = ComputePrincipalFrame(link.com, link.mass > 0.0 ? link.inertia : Mat3(Mat3::Identity() * 1e-8));
    if (link.shapes.empty()) continue;
    btCompoundShape* compound = NewCompound();
    const Pose to_body = body.frame.pose.inverse();
    for (const Shape& shape : link.shapes) {
      if (shape.type == Shape::Type::kMesh) {
        // The hull of each part, its vertices taken to the body frame directly.
        for (const MeshPart& part : shape.mesh.parts) {
          std::vector<Vec3> points;
          for (const Vec3& v : part.vertices) points.push_back(to_body * (shape.origin * v));
          if (points.size() < 4) continue;
          auto hull = MakeDynamicsHull(points);
          compound->addChildShape(btTransform::getIdentity(), hull.get());
          dynamics_leaves_.push_back(std::move(hull));
        }
        continue;
      }
      std::unique_ptr<btCollisionShape> leaf = MakeDynamicsLeaf(shape);
      if (!leaf) continue;
      compound->addChildShape(ToBt(to_body * shape.origin), leaf.get());
      dynamics_leaves_.push_back(std::move(leaf));
    }
    if (compound->getNumChildShapes() > 0) body.shape = Simplify(compound);
  }
}

std::shared_ptr<const SceneGeometry> BuildSceneGeometry(const Scene& scene, const GeometryOptions& options) {
  return std::make_shared<const SceneGeometry>(scene, options);
}

const GeometryOptions& GeometryOptionsOf(const SceneGeometry& geometry) { return geometry.options(); }

const Decomposition* ObjectDecomposition(const SceneGeometry& geometry) { return geometry.decomposition(); }

void PrepareDynamics(const SceneGeometry& geometry) { geometry.object_body(); }

}  // namespace graspsim
