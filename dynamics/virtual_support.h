// The virtual support of the closing phase (docs/design.md section 7): a spring-damper that
// holds the object toward its start pose with a force of at most `max_force` and a torque of at
// most `max_torque` — the environment's friction in the paper's argument, so that an unbalanced
// hand pushes the object away. Pure arithmetic on the body's state; no engine types.
#pragma once

#include "core/types.h"

namespace graspsim {

struct VirtualSupport {
  Vec3 start_com{Vec3::Zero()};          // world (m)
  Mat3 start_rotation{Mat3::Identity()}; // body frame in the world at the start
  double k_lin{0.0};                     // N/m
  double c_lin{0.0};                     // N s/m
  double k_rot{0.0};                     // N m/rad
  Vec3 sqrt_moments{Vec3::Zero()};       // sqrt of the principal moments (sqrt(kg) m)
  double max_force{0.0};                 // N
  double max_torque{0.0};                // N m

  // Force and torque (world, about the com) on a body at com `x`, velocity `v`, orientation
  // `r` (body in world) and angular velocity `w` (world).
  void Wrench(const Vec3& x, const Vec3& v, const Mat3& r, const Vec3& w, Vec3* force, Vec3* torque) const;
};

// The support at the object's start pose: force clamp `max_force`, torque clamp max_force * rho,
// each reached at `travel` (m; travel of arc at rho). The stiffness is capped so that the
// explicit spring-damper stays well inside its stability limit (omega dt <= 0.5 on every
// axis); every principal axis is critically damped.
VirtualSupport MakeVirtualSupport(const Vec3& start_com, const Mat3& start_rotation, double mass,
                                  const Vec3& moments, double max_force, double rho, double travel,
                                  double dt);

}  // namespace graspsim
