#include "dynamics/bullet/separation.h"

#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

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

// The box of the vertices along the orthonormal `axes` (rows), as HullBounds.
HullBounds BoxAlong(const btConvexHullShape& hull, const btMatrix3x3& axes) {
  btVector3 lo, hi;
  VertexBox(hull, btTransform(axes), &lo, &hi);
  HullBounds b;
  b.frame.setBasis(axes.transpose());            // the box axes as columns, in the hull frame
  b.frame.setOrigin(b.frame.getBasis() * (0.5 * (lo + hi)));
  b.half = 0.5 * (hi - lo);
  return b;
}

double Volume(const HullBounds& b) { return b.half.x() * b.half.y() * b.half.z(); }

// Rows: the eigenvectors of the points' covariance (a right-handed frame).
btMatrix3x3 PrincipalAxes(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const auto& p : points) c += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  Eigen::Matrix3d v = eig.eigenvectors();
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  return btMatrix3x3(v(0, 0), v(1, 0), v(2, 0), v(0, 1), v(1, 1), v(2, 1), v(0, 2), v(1, 2), v(2, 2));
}

// Rows: `n` and the principal axes of the points projected on the plane normal to it.
btMatrix3x3 FaceAxes(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& n) {
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  double sxx = 0, sxy = 0, syy = 0, mx = 0, my = 0;
  for (const auto& p : points) {
    mx += p.dot(e1);
    my += p.dot(e2);
  }
  mx /= static_cast<double>(points.size());
  my /= static_cast<double>(points.size());
  for (const auto& p : points) {
    const double x = p.dot(e1) - mx, y = p.dot(e2) - my;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  const Eigen::Vector3d a = std::cos(angle) * e1 + std::sin(angle) * e2, b = n.cross(a);
  return btMatrix3x3(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), n.x(), n.y(), n.z());
}

// Two boxes (frames in world, half extents) farther apart than `gap` along one of their 15
// separating axes.
bool BoxesApart(const btVector3& a_half, const btTransform& a_world, const btVector3& b_half, const btTransform& b_world,
                double gap) {
  const btTransform b_in_a = a_world.inverseTimes(b_world);
  const btMatrix3x3& r = b_in_a.getBasis();  // b's axes in a's frame (columns)
  const btVector3& t = b_in_a.getOrigin();
  btMatrix3x3 m;  // |r|, with a small floor so that near-parallel edges give no false axis
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = std::abs(r[i][j]) + 1e-12;
  for (int i = 0; i < 3; ++i)  // a's axes
    if (std::abs(t[i]) - a_half[i] - m[i].dot(b_half) > gap) return true;
  const btVector3 u = t * r;  // t along b's axes (r^T t)
  for (int j = 0; j < 3; ++j)  // b's axes
    if (std::abs(u[j]) - b_half[j] - (m[0][j] * a_half[0] + m[1][j] * a_half[1] + m[2][j] * a_half[2]) > gap)
      return true;
  for (int i = 0; i < 3; ++i) {  // a_i x b_j, of length sqrt(1 - r_ij^2)
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double length = std::sqrt(std::max(0.0, 1.0 - r[i][j] * r[i][j]));
      if (length < 1e-6) continue;
      const double ra = a_half[i1] * m[i2][j] + a_half[i2] * m[i1][j];
      const double rb = b_half[j1] * m[i][j2] + b_half[j2] * m[i][j1];
      if (std::abs(t[i2] * r[i1][j] - t[i1] * r[i2][j]) - ra - rb > gap * length) return true;
    }
  }
  return false;
}

}  // namespace

HullBounds HullVertexBounds(const btConvexHullShape& hull) {
  HullBounds best = BoxAlong(hull, btMatrix3x3::getIdentity());
  if (hull.getNumPoints() < 4) return best;
  std::vector<Eigen::Vector3d> points;
  points.reserve(hull.getNumPoints());
  for (int i = 0; i < hull.getNumPoints(); ++i) {
    const btVector3 v = hull.getUnscaledPoints()[i] * hull.getLocalScaling();
    points.emplace_back(v.x(), v.y(), v.z());
  }
  auto consider = [&](const btMatrix3x3& axes) {
    const HullBounds b = BoxAlong(hull, axes);
    if (Volume(b) < 0.999 * Volume(best)) best = b;  // strictly smaller: ties keep the hull frame
  };
  consider(PrincipalAxes(points));
  if (const btConvexPolyhedron* poly = hull.getConvexPolyhedron(); poly && hull.getLocalScaling() == btVector3(1, 1, 1))
    for (int f = 0; f < poly->m_faces.size(); ++f) {
      const btScalar* plane = poly->m_faces[f].m_plane;
      consider(FaceAxes(points, Eigen::Vector3d(plane[0], plane[1], plane[2]).normalized()));
    }
  return best;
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
  if (bounds && BoxesApart(half, box_world, bounds->half, hull_world * bounds->frame, gap)) return true;
  const btTransform hull_in_box = box_world.inverseTimes(hull_world);
  const btVector3& scale = hull.getLocalScaling();
  btVector3 lo, hi;
  VertexBox(hull, hull_in_box, &lo, &hi);
  for (int k = 0; k < 3; ++k)
    if (lo[k] - half[k] > gap || -half[k] - hi[k] > gap) return true;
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
  if (BoxesApart(a_box.half, a_box_world, b_box.half, b_box_world, gap)) return true;
  // Each hull's vertices against the other's vertex box, along that box's axes.
  auto vertices_apart = [gap](const btConvexHullShape& h, const btTransform& h_world, const btVector3& half,
                              const btTransform& box_world) {
    btVector3 lo, hi;
    VertexBox(h, box_world.inverseTimes(h_world), &lo, &hi);
    for (int k = 0; k < 3; ++k)
      if (lo[k] - half[k] > gap || -half[k] - hi[k] > gap) return true;
    return false;
  };
  return vertices_apart(b, b_world, a_box.half, a_box_world) || vertices_apart(a, a_world, b_box.half, b_box_world);
}

}  // namespace graspsim::internal
