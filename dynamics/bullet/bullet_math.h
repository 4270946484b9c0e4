// Eigen to Bullet and back (internal to the Bullet adapter): vectors, poses, rotations. Their
// own namespace: core has its own for its proximity shapes.
#pragma once

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

#include "core/types.h"

namespace graspsim::internal::bt {

inline btVector3 ToBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 FromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

inline btTransform ToBt(const Pose& p) {
  const Mat3& r = p.linear();
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, ToBt(p.translation()));
}

inline Pose FromBt(const btTransform& t) {
  Pose p = Pose::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.linear()(i, j) = b[i][j];
  p.translation() = FromBt(t.getOrigin());
  return p;
}

inline btQuaternion ToBtQuaternion(const Mat3& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

}  // namespace graspsim::internal::bt
