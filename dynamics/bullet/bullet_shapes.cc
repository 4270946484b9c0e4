#include "dynamics/bullet/bullet_shapes.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/scene.h"
#include "dynamics/bullet/bullet_math.h"
#include "dynamics/bullet/separation.h"

namespace graspsim::internal {
namespace {

using bt::FromBt;
using bt::ToBt;

// The compound's only child when it sits at the body frame (a compound costs a level of
// midphase per pair), else the compound.
btCollisionShape* Simplify(btCompoundShape* compound) {
  if (compound->getNumChildShapes() != 1) return compound;
  const Pose p = FromBt(compound->getChildTransform(0));
  if ((p.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff() > 1e-12) return compound;
  return compound->getChildShape(0);
}

}  // namespace

const BulletShapes& BulletShapes::Of(const SceneGeometry& geometry, const DynamicsOptions& options) {
  char key[64];
  std::snprintf(key, sizeof(key), "bullet margin %.17g polyhedral %d", options.dynamics_margin,
                options.polyhedral_contacts ? 1 : 0);
  const double margin = options.dynamics_margin;
  const bool polyhedral = options.polyhedral_contacts;
  return static_cast<const BulletShapes&>(geometry.engine_shapes(key, [&geometry, margin, polyhedral] {
    return std::make_unique<const BulletShapes>(geometry, margin, polyhedral);
  }));
}

BulletShapes::BulletShapes(const SceneGeometry& geometry, double margin, bool polyhedral)
    : margin_(margin), polyhedral_(polyhedral) {
  BuildHand(geometry);
  table_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  BuildObject(geometry);
}

BulletShapes::~BulletShapes() = default;

btCompoundShape* BulletShapes::NewCompound() {
  compounds_.push_back(std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/true));
  compounds_.back()->setMargin(margin_);
  return compounds_.back().get();
}

std::unique_ptr<btConvexHullShape> BulletShapes::MakeHull(const std::vector<Vec3>& points) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec3& p : points) hull->addPoint(ToBt(p), false);
  hull->recalcLocalAabb();
  hull->setMargin(margin_);
  if (polyhedral_) hull->initializePolyhedralFeatures();
  hull_bounds_.push_back(std::make_unique<HullBounds>(HullVertexBounds(*hull)));
  KeepHullBounds(hull.get(), hull_bounds_.back().get());
  return hull;
}

std::unique_ptr<btCollisionShape> BulletShapes::MakeLeaf(const Shape& shape) const {
  const double m = margin_;
  switch (shape.type) {
    case Shape::Type::kBox: {
      auto box = std::make_unique<btBoxShape>(ToBt(0.5 * shape.box_size));
      box->setMargin(std::min(m, 0.25 * shape.box_size.minCoeff()));
      if (polyhedral_) box->initializePolyhedralFeatures();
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

void BulletShapes::BuildHand(const SceneGeometry& geometry) {
  const Hand& hand = geometry.scene().hand;
  link_bodies_.resize(hand.links.size());
  for (size_t i = 0; i < hand.links.size(); ++i) {
    const Link& link = hand.links[i];
    BulletBody& body = link_bodies_[i];
    body.frame = geometry.link_frame(static_cast<int>(i));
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
          auto hull = MakeHull(points);
          compound->addChildShape(btTransform::getIdentity(), hull.get());
          leaves_.push_back(std::move(hull));
        }
        continue;
      }
      std::unique_ptr<btCollisionShape> leaf = MakeLeaf(shape);
      if (!leaf) continue;
      compound->addChildShape(ToBt(to_body * shape.origin), leaf.get());
      leaves_.push_back(std::move(leaf));
    }
    if (compound->getNumChildShapes() > 0) body.shape = Simplify(compound);
  }
}

void BulletShapes::BuildObject(const SceneGeometry& geometry) {
  object_body_.frame = geometry.object_frame();
  const Pose to_body = object_body_.frame.pose.inverse();
  btCompoundShape* compound = NewCompound();
  for (const MeshPart& part : geometry.object_pieces()) {
    if (part.vertices.size() < 4) continue;
    std::vector<Vec3> points;
    points.reserve(part.vertices.size());
    for (const Vec3& v : part.vertices) points.push_back(to_body * v);
    auto hull = MakeHull(points);
    compound->addChildShape(btTransform::getIdentity(), hull.get());
    leaves_.push_back(std::move(hull));
  }
  if (compound->getNumChildShapes() == 0)
    throw std::invalid_argument("SceneGeometry: the object mesh has no part with volume");
  object_body_.shape = Simplify(compound);
}

}  // namespace graspsim::internal
