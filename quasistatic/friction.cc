#include "quasistatic/friction.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace graspsim {
namespace {

// Unit normal, or throws for a zero or non-finite vector.
Vec3 UnitNormal(const Vec3& normal) {
  const double norm = normal.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    throw std::invalid_argument("friction cone: the contact normal must be a non-zero finite vector");
  }
  return normal / norm;
}

}  // namespace

Vec3 FirstTangent(const Vec3& normal) {
  const Vec3 n = UnitNormal(normal);
  // Cross with the world axis least aligned with n (lowest index on ties): well conditioned.
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  return n.cross(Vec3::Unit(axis)).normalized();
}

Mat3X FrictionEdges(const Vec3& normal, double mu, int k) {
  if (k < 3) throw std::invalid_argument("friction cone: needs k >= 3 edges, got " + std::to_string(k));
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    throw std::invalid_argument("friction cone: mu must be finite and >= 0");
  }
  const Vec3 n = UnitNormal(normal);
  const Vec3 t0 = FirstTangent(n);
  const Vec3 t1 = n.cross(t0);
  Mat3X edges(3, k);
  for (int e = 0; e < k; ++e) {
    const double angle = 2.0 * kPi * e / k;
    edges.col(e) = n + mu * (std::cos(angle) * t0 + std::sin(angle) * t1);  // eq. (2)
  }
  return edges;
}

Vec6 ContactWrench(const Vec3& force, const Vec3& point, const Vec3& com, double rho) {
  if (!(rho > 0.0)) throw std::invalid_argument("contact wrench: rho must be > 0");
  Vec6 w;
  w.head<3>() = force;
  w.tail<3>() = (point - com).cross(force) / rho;  // eq. (7), torque scaled by rho
  return w;
}

Mat6X ContactWrenches(const Mat3X& forces, const Vec3& point, const Vec3& com, double rho) {
  Mat6X w(6, forces.cols());
  for (Eigen::Index e = 0; e < forces.cols(); ++e) w.col(e) = ContactWrench(forces.col(e), point, com, rho);
  return w;
}

}  // namespace graspsim
