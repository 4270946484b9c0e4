#include "dynamics/virtual_support.h"

#include <algorithm>
#include <cmath>

namespace graspsim {
namespace {

// Scales `v` down to length at most `limit`.
Vec3 ClampNorm(const Vec3& v, double limit) {
  const double n = v.norm();
  return n > limit && n > 0.0 ? Vec3(v * (limit / n)) : v;
}

}  // namespace

void VirtualSupport::Wrench(const Vec3& x, const Vec3& v, const Mat3& r, const Vec3& w, Vec3* force,
                            Vec3* torque) const {
  *force = ClampNorm(-k_lin * (x - start_com) - c_lin * v, max_force);
  const Eigen::AngleAxisd err(r * start_rotation.transpose());
  // Damping matrix 2 sqrt(k I): every principal axis critically damped.
  const Vec3 w_body = r.transpose() * w;
  const Vec3 damp = r * (2.0 * std::sqrt(k_rot) * sqrt_moments.cwiseProduct(w_body));
  *torque = ClampNorm(-k_rot * err.angle() * err.axis() - damp, max_torque);
}

VirtualSupport MakeVirtualSupport(const Vec3& start_com, const Mat3& start_rotation, double mass,
                                  const Vec3& moments, double max_force, double rho, double travel,
                                  double dt) {
  VirtualSupport support;
  support.start_com = start_com;
  support.start_rotation = start_rotation;
  support.max_force = max_force;
  support.max_torque = max_force * rho;
  const double cap = 0.25 / (dt * dt);
  support.k_lin = std::min(support.max_force / travel, cap * mass);
  support.c_lin = 2.0 * std::sqrt(support.k_lin * mass);
  const double arm = std::max(rho, 1e-3);
  support.k_rot = std::min(support.max_torque / (travel / arm), cap * moments.minCoeff());
  support.sqrt_moments = moments.cwiseSqrt();
  return support;
}

}  // namespace graspsim
