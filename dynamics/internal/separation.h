// Separating-axis bounds on the distance between convex cores, in terms of no engine (internal to
// dynamics): the oriented boxes around convex pieces and the tests that the engine adapters'
// separation pretests (DynamicsOptions::separation_pretest) put before their narrow phase. Each
// test is a lower bound of the distance, never true for shapes closer than the gap it is given.
#pragma once

#include <vector>

#include "core/types.h"

namespace graspsim::internal {

// A box in a shape's frame: its axes (columns, a rotation), centre and half extents.
struct OrientedBox {
  Mat3 axes{Mat3::Identity()};
  Vec3 center{Vec3::Zero()};
  Vec3 half{Vec3::Zero()};
};

// The smallest box around `points` among those aligned with their frame, with the points'
// principal axes, or with one of `normals` (unit) and the principal axes of the points in the
// plane normal to it. Ties keep the frame's own axes.
OrientedBox FitVertexBox(const std::vector<Vec3>& points, const std::vector<Vec3>& normals = {});

// Two boxes, each given by its half extents and its frame in a common one (rotation, centre),
// farther apart than `gap` along one of their 15 separating axes (each box's 3 face axes and the
// 9 cross products of an axis of each).
bool BoxesApart(const Vec3& a_half, const Mat3& a_rotation, const Vec3& a_center, const Vec3& b_half,
                const Mat3& b_rotation, const Vec3& b_center, double gap);

// Whether `points` (3 x n, column-major, float or double) mapped by `rotation`, `translation`
// into a box's frame lie beyond the box of `half` extents (centred at its origin) by more than
// `gap` along one of its axes.
template <typename Real>
bool PointsBeyondBox(const Real* points, int n, const Mat3& rotation, const Vec3& translation, const Vec3& half,
                     double gap) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (int i = 0; i < n; ++i) {
    const Vec3 v = rotation * Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]) + translation;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (int k = 0; k < 3; ++k)
    if (lo[k] - half[k] > gap || -half[k] - hi[k] > gap) return true;
  return false;
}

}  // namespace graspsim::internal
