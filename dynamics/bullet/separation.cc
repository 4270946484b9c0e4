#include "dynamics/bullet/separation.h"

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>

#include <vector>

#include "dynamics/bullet/bullet_math.h"
#include "dynamics/internal/separation.h"

namespace graspsim::internal {
namespace {

// The box of the hull's (scaled) vertices mapped by `to`: lowest and highest coordinates.
void VertexBox(const btConvexHullShape& hull, const btTransform& to, btVector3* lo, btVector3* hi) {
  *lo = btVector3(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
  *hi = -*lo;
  for (int i = 0; i < hull.getNumPoints(); ++i) {
    const btVector3 v = to(hull.getUnscaledPoints()[i] * hull.getLocalScaling());
    lo->setMin(v);
    hi->setMax(v);
  }
}

// Whether the hull's vertices mapped by `to` into a box's frame lie beyond the box of `half`
// extents (centred at its origin) by more than `gap` along one of its axes.
bool VerticesBeyondBox(const btConvexHullShape& hull, const btTransform& to, const btVector3& half, double gap) {
  btVector3 lo, hi;
  VertexBox(hull, to, &lo, &hi);
  for (int k = 0; k < 3; ++k)
    if (lo[k] - half[k] > gap || -half[k] - hi[k] > gap) return true;
  return false;
}

// Two boxes, each its half extents and its frame in world, apart by more than `gap` (BoxesApart).
bool WorldBoxesApart(const btVector3& a_half, const btTransform& a_world, const btVector3& b_half,
                     const btTransform& b_world, double gap) {
  const Pose a = bt::FromBt(a_world), b = bt::FromBt(b_world);
  return BoxesApart(bt::FromBt(a_half), a.linear(), a.translation(), bt::FromBt(b_half), b.linear(), b.translation(),
                    gap);
}

}  // namespace

HullBounds HullVertexBounds(const btConvexHullShape& hull) {
  std::vector<Vec3> points, normals;
  points.reserve(hull.getNumPoints());
  for (int i = 0; i < hull.getNumPoints(); ++i) points.push_back(bt::FromBt(hull.getUnscaledPoints()[i] * hull.getLocalScaling()));
  if (const btConvexPolyhedron* poly = hull.getConvexPolyhedron(); poly && hull.getLocalScaling() == btVector3(1, 1, 1))
    for (int f = 0; f < poly->m_faces.size(); ++f) {
      const btScalar* plane = poly->m_faces[f].m_plane;
      normals.emplace_back(plane[0], plane[1], plane[2]);
    }
  const OrientedBox box = FitVertexBox(points, normals);
  Pose frame = Pose::Identity();
  frame.linear() = box.axes;
  frame.translation() = box.center;
  return {bt::ToBt(frame), bt::ToBt(box.half)};
}

const HullBounds* HullBoundsOf(const btConvexHullShape& hull) {
  return static_cast<const HullBounds*>(hull.getUserPointer());
}

void KeepHullBounds(btConvexHullShape* hull, const HullBounds* bounds) {
  hull->setUserPointer(const_cast<HullBounds*>(bounds));
}

bool BoxHullCoresApart(const btBoxShape& box, const btTransform& box_world, const btConvexHullShape& hull,
                       const btTransform& hull_world, double gap, const HullBounds* bounds) {
  constexpr double kPlaneTolerance = 1e-9;  // m, the hull's face planes against its vertices
  const btVector3 half = box.getHalfExtentsWithoutMargin();
  // The hull lies in its vertex box: the two boxes' 15 axes bound the distance too.
  if (bounds && WorldBoxesApart(half, box_world, bounds->half, hull_world * bounds->frame, gap)) return true;
  const btTransform hull_in_box = box_world.inverseTimes(hull_world);
  const btVector3& scale = hull.getLocalScaling();
  if (VerticesBeyondBox(hull, hull_in_box, half, gap)) return true;
  const btConvexPolyhedron* poly = hull.getConvexPolyhedron();
  if (!poly || scale != btVector3(1, 1, 1)) return false;
  // Face f: n.x + d <= 0 on the hull (n outward, unit); the box core's lowest point along n.
  const btTransform box_in_hull = hull_in_box.inverse();
  const btMatrix3x3& r = box_in_hull.getBasis();
  for (int f = 0; f < poly->m_faces.size(); ++f) {
    const btScalar* plane = poly->m_faces[f].m_plane;
    const btVector3 n(plane[0], plane[1], plane[2]);
    const double box_low = n.dot(box_in_hull.getOrigin()) - std::abs(n.dot(r.getColumn(0))) * half[0] -
                           std::abs(n.dot(r.getColumn(1))) * half[1] - std::abs(n.dot(r.getColumn(2))) * half[2];
    if (box_low + plane[3] > gap + kPlaneTolerance) return true;
  }
  return false;
}

bool HullsCoresApart(const btConvexHullShape& a, const btTransform& a_world, const HullBounds& a_box,
                     const btConvexHullShape& b, const btTransform& b_world, const HullBounds& b_box, double gap) {
  const btTransform a_box_world = a_world * a_box.frame, b_box_world = b_world * b_box.frame;
  if (WorldBoxesApart(a_box.half, a_box_world, b_box.half, b_box_world, gap)) return true;
  // Each hull's vertices against the other's vertex box, along that box's axes.
  return VerticesBeyondBox(b, a_box_world.inverseTimes(b_world), a_box.half, gap) ||
         VerticesBeyondBox(a, b_box_world.inverseTimes(a_world), b_box.half, gap);
}

}  // namespace graspsim::internal
