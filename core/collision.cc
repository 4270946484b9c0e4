// The Bullet collision adapter: GJK/EPA closest points between convex link shapes and the
// object's convex parts. No collision world is built; shapes are posed per query.
#include "core/collision.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <limits>

namespace graspsim {
namespace {

btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 FromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

btTransform ToBt(const Pose& p) {
  const Mat3 r = p.linear();
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, ToBt(p.translation()));
}

std::unique_ptr<btConvexHullShape> HullShape(const std::vector<Vec3>& vertices) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Vec3& v : vertices) hull->addPoint(ToBt(v), false);
  hull->recalcLocalAabb();
  hull->setMargin(0.0);
  return hull;
}

// Lower bound of the distance between two axis-aligned boxes (0 when they overlap).
double AabbGap(const btVector3& amin, const btVector3& amax, const btVector3& bmin, const btVector3& bmax) {
  double sq = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double gap = std::max({bmin[i] - amax[i], amin[i] - bmax[i], 0.0});
    sq += gap * gap;
  }
  return std::sqrt(sq);
}

}  // namespace

struct CollisionWorld::Impl {
  struct LinkShape {
    int link;
    Pose origin;  // shape frame in the link frame
    std::unique_ptr<btConvexShape> shape;
  };
  struct Part {
    std::unique_ptr<btConvexHullShape> shape;
    btVector3 aabb_min, aabb_max;  // object frame
  };
  std::vector<LinkShape> shapes;
  std::vector<std::vector<int>> shapes_of_link;
  std::vector<Part> parts;
  btGjkEpaPenetrationDepthSolver epa;

  // Closest pair between one link shape (posed) and one part; false if GJK found nothing.
  bool Closest(const LinkShape& ls, const btTransform& shape_tf, int part, ContactPoint* out) {
    btVoronoiSimplexSolver simplex;
    btGjkPairDetector gjk(ls.shape.get(), parts[part].shape.get(), &simplex, &epa);
    btDiscreteCollisionDetectorInterface::ClosestPointInput input;
    input.m_transformA = shape_tf;
    input.m_transformB.setIdentity();
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    if (!result.m_hasResult) return false;
    const Vec3 normal_on_object = FromBt(result.m_normalOnBInWorld);  // object -> link
    out->link = ls.link;
    out->part = part;
    out->distance = result.m_distance;
    out->point = FromBt(result.m_pointInWorld);
    out->link_point = out->point + normal_on_object * result.m_distance;
    out->normal = -normal_on_object.normalized();
    return true;
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()), hand_(&scene.hand) {
  impl_->shapes_of_link.resize(scene.hand.links.size());
  for (int l = 0; l < scene.hand.NumLinks(); ++l) {
    for (const Shape& s : scene.hand.links[l].shapes) {
      std::unique_ptr<btConvexShape> shape;
      switch (s.type) {
        case Shape::Type::kBox: shape = std::make_unique<btBoxShape>(ToBt(0.5 * s.box_size)); break;
        case Shape::Type::kCylinder:
          shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, 0.5 * s.length));
          break;
        case Shape::Type::kSphere: shape = std::make_unique<btSphereShape>(s.radius); break;
        case Shape::Type::kMesh: {
          // A link mesh is used through its convex hull, one hull per part.
          for (const MeshPart& part : s.mesh.parts) {
            impl_->shapes_of_link[l].push_back(static_cast<int>(impl_->shapes.size()));
            impl_->shapes.push_back({l, s.origin, HullShape(part.vertices)});
          }
          continue;
        }
      }
      if (s.type != Shape::Type::kSphere) shape->setMargin(0.0);
      impl_->shapes_of_link[l].push_back(static_cast<int>(impl_->shapes.size()));
      impl_->shapes.push_back({l, s.origin, std::move(shape)});
    }
  }
  for (const MeshPart& part : scene.object.mesh.parts) {
    Impl::Part p;
    p.shape = HullShape(part.vertices);
    btTransform id;
    id.setIdentity();
    p.shape->getAabb(id, p.aabb_min, p.aabb_max);
    impl_->parts.push_back(std::move(p));
  }
  SetHandState(Pose::Identity(), scene.hand.RestPosture());
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::SetHandState(const Pose& palm_in_object, const VecX& q) {
  ForwardKinematics(*hand_, palm_in_object, q, &link_poses_);
}

void CollisionWorld::VisitPairs(int link, const std::function<double()>& bound,
                                const std::function<void(const ContactPoint&)>& visit) const {
  for (int s : impl_->shapes_of_link[link]) {
    const Impl::LinkShape& ls = impl_->shapes[s];
    const btTransform tf = ToBt(link_poses_[link] * ls.origin);
    btVector3 smin, smax;
    ls.shape->getAabb(tf, smin, smax);
    for (size_t p = 0; p < impl_->parts.size(); ++p) {
      if (AabbGap(smin, smax, impl_->parts[p].aabb_min, impl_->parts[p].aabb_max) > bound()) continue;
      ContactPoint cp;
      ++num_queries_;
      if (impl_->Closest(ls, tf, static_cast<int>(p), &cp)) visit(cp);
    }
  }
}

double CollisionWorld::LinkDistance(int link, ContactPoint* closest, double max_distance) const {
  double best = std::numeric_limits<double>::infinity();
  VisitPairs(link, [&] { return std::min(best, max_distance); },
             [&](const ContactPoint& cp) {
               if (cp.distance < best) {
                 best = cp.distance;
                 if (closest) *closest = cp;
               }
             });
  return best;
}

double CollisionWorld::HandDistance(int* closest_link) const {
  double best = std::numeric_limits<double>::infinity();
  for (int l = 0; l < hand_->NumLinks(); ++l) {
    const double d = LinkDistance(l, nullptr, best);
    if (d < best) {
      best = d;
      if (closest_link) *closest_link = l;
    }
  }
  return best;
}

std::vector<ContactPoint> CollisionWorld::LinkContacts(int link, double tolerance) const {
  std::vector<ContactPoint> out;
  VisitPairs(link, [&] { return tolerance; },
             [&](const ContactPoint& cp) {
               if (cp.distance <= tolerance) out.push_back(cp);
             });
  return out;
}

}  // namespace graspsim
