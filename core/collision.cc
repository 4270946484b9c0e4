// Collision queries: GJK/EPA closest points between the posed convex link shapes and the
// object's convex parts, the proximity role of the scene's geometry. No collision world is
// built; shapes are posed per query. With patches, a touching pair becomes the corners of its
// contact polygon (internal/contact_patch.h).
#include "core/collision.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/internal/proximity_geometry.h"
#include "core/internal/contact_patch.h"
#include "core/internal/surface_proximity.h"

namespace graspsim {
namespace {

using internal::FromBt;
using internal::ToBt;

// Contacts of one patch closer than this to each other are one contact (m).
constexpr double kPatchSpacing = 0.002;

// At most this many patch corners per (link shape, object part) pair.
constexpr int kPatchMaxPoints = 8;

// The points of a posed link shape that can lie flat against a plane of normal `normal` (object
// frame): its corners, and for a cylinder the two ends of the generator that reaches farthest
// along the normal (a side lying on a face is that line). None for a sphere.
std::vector<Vec3> PatchPoints(const internal::ProximityShape& ls, const Pose& shape_pose, const Vec3& normal) {
  std::vector<Vec3> out;
  out.reserve(ls.corners.size() + 2);
  for (const Vec3& c : ls.corners) out.push_back(shape_pose * c);
  if (ls.cylinder_radius > 0.0) {
    const Vec3 m = shape_pose.linear().transpose() * normal;
    const double radial = std::hypot(m.x(), m.y());
    if (radial > 1e-12)
      for (double z : {-ls.cylinder_half_length, ls.cylinder_half_length})
        out.push_back(shape_pose * Vec3(ls.cylinder_radius * m.x() / radial, ls.cylinder_radius * m.y() / radial, z));
  }
  return out;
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

// Closest pair between one posed link shape and one object part; false if GJK found nothing.
bool Closest(const internal::ProximityShape& ls, const btTransform& shape_tf,
             const internal::ProximityPart& part, int part_index, ContactPoint* out) {
  btGjkEpaPenetrationDepthSolver epa;
  btVoronoiSimplexSolver simplex;
  btGjkPairDetector gjk(ls.shape.get(), part.shape.get(), &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = shape_tf;
  input.m_transformB.setIdentity();
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  if (!result.m_hasResult) return false;
  const Vec3 normal_on_object = FromBt(result.m_normalOnBInWorld);  // object -> link
  out->link = ls.link;
  out->part = part_index;
  out->distance = result.m_distance;
  out->point = FromBt(result.m_pointInWorld);
  out->link_point = out->point + normal_on_object * result.m_distance;
  out->normal = -normal_on_object.normalized();
  return true;
}

}  // namespace

CollisionWorld::CollisionWorld(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry)
    : geometry_(std::move(geometry)), hand_(&scene.hand) {
  surface_hints_.assign(geometry_->proximity().link_shapes().size(), -1);
  SetHandState(Pose::Identity(), scene.hand.RestPosture());
}

CollisionWorld::CollisionWorld(const Scene& scene) : CollisionWorld(scene, BuildSceneGeometry(scene)) {}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::SetHandState(const Pose& palm_in_object, const VecX& q) {
  ForwardKinematics(*hand_, palm_in_object, q, &link_poses_);
}

void CollisionWorld::VisitPairs(int link, const std::function<double()>& bound,
                                const std::function<void(const ContactPoint&, int shape)>& visit) const {
  const std::vector<internal::ProximityPart>& parts = geometry_->proximity().parts();
  const internal::SurfaceProximity* surface = geometry_->proximity().surface();
  for (int s : geometry_->proximity().shapes_of_link(link)) {
    const internal::ProximityShape& ls = geometry_->proximity().link_shapes()[s];
    const Pose shape_pose = link_poses_[link] * ls.origin;
    const btTransform tf = ToBt(shape_pose);
    btVector3 smin, smax;
    ls.shape->getAabb(tf, smin, smax);
    if (surface) {
      const BoundingBox& b = surface->bounds();
      if (AabbGap(smin, smax, ToBt(b.min), ToBt(b.max)) > bound()) continue;
      ContactPoint cp;
      ++num_queries_;
      if (surface->Closest(s, shape_pose, &cp, bound(), &surface_hints_[s])) {
        cp.link = link;
        visit(cp, s);
      }
      continue;
    }
    for (size_t p = 0; p < parts.size(); ++p) {
      if (AabbGap(smin, smax, parts[p].aabb_min, parts[p].aabb_max) > bound()) continue;
      ContactPoint cp;
      ++num_queries_;
      if (Closest(ls, tf, parts[p], static_cast<int>(p), &cp)) visit(cp, s);
    }
  }
}

double CollisionWorld::LinkDistance(int link, ContactPoint* closest, double max_distance) const {
  double best = std::numeric_limits<double>::infinity();
  VisitPairs(link, [&] { return std::min(best, max_distance); },
             [&](const ContactPoint& cp, int) {
               if (cp.distance < best) {
                 best = cp.distance;
                 if (closest) *closest = cp;
               }
             });
  return best;
}

double CollisionWorld::HandDistance(int* closest_link, int first) const {
  double best = std::numeric_limits<double>::infinity();
  int best_link = -1;
  if (first >= 0 && first < hand_->NumLinks()) {
    best = LinkDistance(first, nullptr, best);
    if (best < std::numeric_limits<double>::infinity()) best_link = first;
  }
  for (int l = 0; l < hand_->NumLinks(); ++l) {
    if (l == first) continue;
    // A link before `best_link` at the same distance is the one the index order finds first.
    const bool earlier = best_link >= 0 && l < best_link;
    const double d = LinkDistance(l, nullptr, earlier ? std::nextafter(best, std::numeric_limits<double>::infinity()) : best);
    if (d < best || (earlier && d == best)) {
      best = d;
      best_link = l;
    }
  }
  if (closest_link && best_link >= 0) *closest_link = best_link;
  return best;
}

std::vector<ContactPoint> CollisionWorld::SurfaceContacts(int link, double tolerance, bool patches) const {
  const internal::SurfaceProximity* surface = geometry_->proximity().surface();
  std::vector<ContactPoint> out;
  for (int s : geometry_->proximity().shapes_of_link(link)) {
    const internal::ProximityShape& ls = geometry_->proximity().link_shapes()[s];
    const Pose shape_pose = link_poses_[link] * ls.origin;
    ContactPoint cp;
    ++num_queries_;
    if (!surface->Closest(s, shape_pose, &cp, std::nextafter(tolerance, std::numeric_limits<double>::infinity()),
                          &surface_hints_[s]) ||
        cp.distance > tolerance)
      continue;
    cp.link = link;
    out.push_back(cp);
    if (!patches) continue;
    std::vector<ContactPoint> patch = {cp};
    surface->AddPatchPoints(s, shape_pose, tolerance, kPatchSpacing, &patch);
    for (size_t i = 1; i < patch.size(); ++i) {
      patch[i].link = link;
      out.push_back(patch[i]);
    }
  }
  return out;
}

std::vector<ContactPoint> CollisionWorld::LinkContacts(int link, double tolerance, bool patches) const {
  // One surface: the closest pair of each touching link shape, and the patch around it.
  if (geometry_->proximity().surface()) return SurfaceContacts(link, tolerance, true);
  std::vector<ContactPoint> out;
  const internal::PatchOptions patch_options{tolerance, kPatchSpacing, kPatchMaxPoints};
  VisitPairs(link, [&] { return tolerance; },
             [&](const ContactPoint& cp, int s) {
               if (cp.distance > tolerance) return;
               if (!patches) {
                 out.push_back(cp);
                 return;
               }
               const internal::ProximityShape& ls = geometry_->proximity().link_shapes()[s];
               const std::vector<Vec3> link_points = PatchPoints(ls, link_poses_[link] * ls.origin, cp.normal);
               for (const ContactPoint& c :
                    internal::ContactPatch(link_points, geometry_->proximity().parts()[cp.part].vertices, cp, patch_options))
                 out.push_back(c);
             });
  return out;
}

std::vector<ContactPoint> CollisionWorld::LinkPairs(int link, double tolerance) const {
  if (geometry_->proximity().surface()) return SurfaceContacts(link, tolerance, false);
  return LinkContacts(link, tolerance, false);
}

}  // namespace graspsim
