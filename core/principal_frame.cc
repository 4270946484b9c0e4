#include "core/principal_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace graspsim {

PrincipalFrame ComputePrincipalFrame(const Vec3& com, const Mat3& inertia) {
  PrincipalFrame frame;
  frame.pose.translation() = com;
  const Mat3 sym = 0.5 * (inertia + inertia.transpose());
  const double off = std::abs(sym(0, 1)) + std::abs(sym(0, 2)) + std::abs(sym(1, 2));
  if (off <= 1e-12 * std::max(sym.trace(), 1e-300)) {
    frame.moments = sym.diagonal();
  } else {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(sym);
    Mat3 axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    frame.pose.linear() = axes;
    frame.moments = eig.eigenvalues();
  }
  frame.moments = frame.moments.cwiseMax(kMinInertia);
  return frame;
}

}  // namespace graspsim
