// A rigid body's principal frame: the frame at its centre of mass whose axes diagonalise its
// inertia, the body frame every dynamics engine of the check wants (docs/design.md section 7).
#pragma once

#include "core/types.h"

namespace graspsim {

// A body frame at the com with principal axes, and the principal moments.
struct PrincipalFrame {
  Pose pose{Pose::Identity()};  // in the frame the com and inertia were given in
  Vec3 moments{Vec3::Ones()};   // kg m^2
};

constexpr double kMinInertia = 1e-10;  // kg m^2, floor for principal moments

// Diagonalizes `inertia` (about `com`); keeps the given axes when it is already diagonal and
// makes the axes right-handed; moments floored at kMinInertia.
PrincipalFrame ComputePrincipalFrame(const Vec3& com, const Mat3& inertia);

}  // namespace graspsim
