// Separating-axis bounds on the distance between two convex collision cores (internal to the
// Bullet adapter): the tests DynamicsOptions::separation_pretest puts before Bullet's GJK for
// box-hull and hull-hull pairs (bullet_world.cc). Each test is a lower bound of the distance, so
// it is never true for shapes closer than the gap it is given.
#pragma once

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

namespace graspsim::internal {

// A box around a hull's vertices: its frame in the hull's frame (origin at the box centre, axes
// the box's) and its half extents.
struct HullBounds {
  btTransform frame{btTransform::getIdentity()};
  btVector3 half{0, 0, 0};
};

// The smallest box around the hull's (scaled) vertices among those aligned with the hull's frame,
// with the vertices' principal axes, or with one of the hull's face normals (polyhedral features)
// and the principal axes of the vertices in that face's plane. Ties keep the hull frame's.
HullBounds HullVertexBounds(const btConvexHullShape& hull);

// The bounds kept with a hull (its user pointer, set by KeepHullBounds), or null.
const HullBounds* HullBoundsOf(const btConvexHullShape& hull);
// Keeps `bounds` with `hull` (it must outlive the hull's use).
void KeepHullBounds(btConvexHullShape* hull, const HullBounds* bounds);

// True when the margin-free cores of `box` (its half extents less the margin) and `hull` (its
// vertices) lie farther apart than `gap` (m) along one of the box's axes or one of the hull's face
// normals (when it has polyhedral features), or, given the hull's vertex box `bounds`, along one
// of the 15 axes of the two boxes.
bool BoxHullCoresApart(const btBoxShape& box, const btTransform& box_world, const btConvexHullShape& hull,
                       const btTransform& hull_world, double gap, const HullBounds* bounds = nullptr);

// True when the cores of two hulls (their vertices) lie farther apart than `gap` (m) along one of
// the 15 axes of their vertex boxes `a_box`, `b_box` (each box's 3 axes and their 9 cross
// products), or when one hull's vertices lie beyond the other's vertex box along one of that
// box's axes.
bool HullsCoresApart(const btConvexHullShape& a, const btTransform& a_world, const HullBounds& a_box,
                     const btConvexHullShape& b, const btTransform& b_world, const HullBounds& b_box, double gap);

}  // namespace graspsim::internal
