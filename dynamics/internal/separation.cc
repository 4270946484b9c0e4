#include "dynamics/internal/separation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace graspsim::internal {
namespace {

// The box of `points` along the orthonormal columns of `axes`.
OrientedBox BoxAlong(const std::vector<Vec3>& points, const Mat3& axes) {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec3& p : points) {
    const Vec3 v = axes.transpose() * p;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  OrientedBox b;
  b.axes = axes;
  b.center = axes * (0.5 * (lo + hi));
  b.half = 0.5 * (hi - lo);
  return b;
}

double Volume(const OrientedBox& b) { return b.half.prod(); }

Mat3 PrincipalAxes(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Mat3 c = Mat3::Zero();
  for (const Vec3& p : points) c += (p - mean) * (p - mean).transpose();
  Mat3 v = Eigen::SelfAdjointEigenSolver<Mat3>(c).eigenvectors();
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  return v;
}

// Columns: a, b, n, with a and b the principal axes of the points projected on the plane normal to n.
Mat3 FaceAxes(const std::vector<Vec3>& points, const Vec3& n) {
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  double mx = 0, my = 0;
  for (const Vec3& p : points) {
    mx += p.dot(e1);
    my += p.dot(e2);
  }
  mx /= static_cast<double>(points.size());
  my /= static_cast<double>(points.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec3& p : points) {
    const double x = p.dot(e1) - mx, y = p.dot(e2) - my;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const Vec3 a = std::cos(angle) * e1 + std::sin(angle) * e2;
  Mat3 axes;
  axes.col(0) = a;
  axes.col(1) = n.cross(a);
  axes.col(2) = n;
  return axes;
}

}  // namespace

OrientedBox FitVertexBox(const std::vector<Vec3>& points, const std::vector<Vec3>& normals) {
  OrientedBox best = BoxAlong(points, Mat3::Identity());
  if (points.size() < 4) return best;
  auto consider = [&](const Mat3& axes) {
    const OrientedBox b = BoxAlong(points, axes);
    if (Volume(b) < 0.999 * Volume(best)) best = b;  // strictly smaller: ties keep the frame's axes
  };
  consider(PrincipalAxes(points));
  for (const Vec3& n : normals)
    if (n.norm() > 0.5) consider(FaceAxes(points, n.normalized()));
  return best;
}

bool BoxesApart(const Vec3& a_half, const Mat3& a_rotation, const Vec3& a_center, const Vec3& b_half,
                const Mat3& b_rotation, const Vec3& b_center, double gap) {
  const Mat3 r = a_rotation.transpose() * b_rotation;           // b's axes in a's frame (columns)
  const Vec3 t = a_rotation.transpose() * (b_center - a_center);  // b's centre in a's frame
  const Mat3 m = r.cwiseAbs().array() + 1e-12;  // a small floor: near-parallel edges give no false axis
  for (int i = 0; i < 3; ++i)  // a's axes
    if (std::abs(t[i]) - a_half[i] - m.row(i).dot(b_half) > gap) return true;
  const Vec3 u = r.transpose() * t;  // t along b's axes
  for (int j = 0; j < 3; ++j)        // b's axes
    if (std::abs(u[j]) - b_half[j] - m.col(j).dot(a_half) > gap) return true;
  for (int i = 0; i < 3; ++i) {  // a_i x b_j, of length sqrt(1 - r_ij^2)
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double length = std::sqrt(std::max(0.0, 1.0 - r(i, j) * r(i, j)));
      if (length < 1e-6) continue;
      const double ra = a_half[i1] * m(i2, j) + a_half[i2] * m(i1, j);
      const double rb = b_half[j1] * m(i, j2) + b_half[j2] * m(i, j1);
      if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) - ra - rb > gap * length) return true;
    }
  }
  return false;
}

}  // namespace graspsim::internal
