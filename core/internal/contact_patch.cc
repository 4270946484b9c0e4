// Contact patches: the overlap of two touching features, in the plane of the contact normal
// (see contact_patch.h).
#include "core/internal/contact_patch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim::internal {
namespace {

using Vec2 = Eigen::Vector2d;

constexpr double kSamePoint = 1e-9;  // m: in-plane points closer than this are one
constexpr double kFlat = 1e-7;       // m: a hull thinner than this is a segment

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Vec2> Hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// A feature's projection: a point (1 entry), a segment (its 2 ends) or a polygon (counter-clockwise).
struct Flat {
  std::vector<Vec2> points;
  double area{0.0};
  int dim() const { return points.size() == 1 ? 0 : (points.size() == 2 ? 1 : 2); }
};

Flat Classify(const std::vector<Vec2>& hull) {
  size_t a = 0, b = 0;
  double best = 0.0;
  for (size_t i = 0; i < hull.size(); ++i)
    for (size_t j = i + 1; j < hull.size(); ++j)
      if ((hull[i] - hull[j]).squaredNorm() > best) {
        best = (hull[i] - hull[j]).squaredNorm();
        a = i;
        b = j;
      }
  if (std::sqrt(best) < kSamePoint) return {{hull.front()}};
  const Vec2 dir = (hull[b] - hull[a]).normalized();
  double lo = 0.0, hi = 0.0;
  for (const Vec2& p : hull) {
    lo = std::min(lo, Cross(dir, p - hull[a]));
    hi = std::max(hi, Cross(dir, p - hull[a]));
  }
  if (hi - lo < kFlat) return {{hull[a], hull[b]}};
  Flat f{hull};
  for (size_t i = 0; i < hull.size(); ++i) f.area += 0.5 * Cross(hull[i], hull[(i + 1) % hull.size()]);
  return f;
}

// Sutherland-Hodgman: the part of `subject` (a point, segment or convex polygon) inside the
// counter-clockwise convex polygon `clipper`.
std::vector<Vec2> Clip(std::vector<Vec2> subject, const std::vector<Vec2>& clipper) {
  for (size_t i = 0; i < clipper.size() && !subject.empty(); ++i) {
    const Vec2 a = clipper[i];
    const Vec2 e = (clipper[(i + 1) % clipper.size()] - a).normalized();
    std::vector<Vec2> out;
    for (size_t j = 0; j < subject.size(); ++j) {
      const Vec2& p = subject[j];
      const Vec2& q = subject[(j + 1) % subject.size()];
      const double sp = Cross(e, p - a), sq = Cross(e, q - a);  // > 0: inside
      const bool p_in = sp >= -kSamePoint, q_in = sq >= -kSamePoint;
      if (p_in) out.push_back(p);
      if (p_in != q_in) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    subject = std::move(out);
  }
  return subject;
}

// The overlap of two segments that lie on one line (within `tolerance`); empty when they cross
// or miss.
std::vector<Vec2> Overlap(const std::vector<Vec2>& s, const std::vector<Vec2>& t, double tolerance) {
  const Vec2 dir = (s[1] - s[0]).normalized();
  if (std::abs(Cross(dir, t[0] - s[0])) > tolerance || std::abs(Cross(dir, t[1] - s[0])) > tolerance) return {};
  const double t0 = dir.dot(t[0] - s[0]), t1 = dir.dot(t[1] - s[0]);
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min((s[1] - s[0]).norm(), std::max(t0, t1));
  if (hi < lo - kSamePoint) return {};
  return {s[0] + lo * dir, s[0] + std::max(lo, hi) * dir};
}

// The overlap of two projected features.
std::vector<Vec2> Intersect(const Flat& a, const Flat& b, double tolerance) {
  if (a.dim() == 2 && b.dim() == 2)
    return a.area >= b.area ? Clip(b.points, a.points) : Clip(a.points, b.points);
  if (a.dim() == 2) return Clip(b.points, a.points);
  if (b.dim() == 2) return Clip(a.points, b.points);
  if (a.dim() == 1 && b.dim() == 1) return Overlap(a.points, b.points, tolerance);
  return {};  // a point, or a crossing: the closest point alone
}

// Up to `max_points` of `points`, each at least `spacing` from those taken: the point farthest
// from their centroid first, then each time the one farthest from those taken.
std::vector<Vec2> Spread(const std::vector<Vec2>& points, double spacing, int max_points) {
  std::vector<Vec2> taken;
  if (points.empty()) return taken;
  Vec2 centroid = Vec2::Zero();
  for (const Vec2& p : points) centroid += p / static_cast<double>(points.size());
  std::vector<double> gap(points.size());
  for (size_t i = 0; i < points.size(); ++i) gap[i] = (points[i] - centroid).norm();
  while (static_cast<int>(taken.size()) < max_points) {
    const size_t i = std::max_element(gap.begin(), gap.end()) - gap.begin();
    if (!taken.empty() && gap[i] < spacing) break;
    taken.push_back(points[i]);
    for (size_t j = 0; j < points.size(); ++j) gap[j] = taken.size() == 1 ? (points[j] - points[i]).norm()
                                                                         : std::min(gap[j], (points[j] - points[i]).norm());
  }
  return taken;
}

}  // namespace

std::vector<ContactPoint> ContactPatch(const std::vector<Vec3>& link_points, const std::vector<Vec3>& object_points,
                                       const ContactPoint& closest, const PatchOptions& options) {
  if (link_points.empty() || object_points.empty()) return {closest};
  const Vec3 n = closest.normal.normalized();
  const Vec3 u = n.unitOrthogonal();
  const Vec3 v = n.cross(u);
  // The supporting planes: the link's farthest reach along n, the object's nearest.
  double link_reach = -std::numeric_limits<double>::infinity();
  double object_reach = std::numeric_limits<double>::infinity();
  for (const Vec3& p : link_points) link_reach = std::max(link_reach, n.dot(p));
  for (const Vec3& p : object_points) object_reach = std::min(object_reach, n.dot(p));
  // Each feature: the points within the tolerance of the other's plane, projected; their mean height.
  auto feature = [&](const std::vector<Vec3>& points, bool link, double* height) {
    std::vector<Vec2> flat;
    double sum = 0.0;
    for (const Vec3& p : points) {
      const double h = n.dot(p);
      if (link ? h < object_reach - options.tolerance : h > link_reach + options.tolerance) continue;
      flat.emplace_back(u.dot(p), v.dot(p));
      sum += h;
    }
    *height = flat.empty() ? 0.0 : sum / static_cast<double>(flat.size());
    return flat;
  };
  double link_height = 0.0, object_height = 0.0;
  const std::vector<Vec2> link_flat = feature(link_points, true, &link_height);
  const std::vector<Vec2> object_flat = feature(object_points, false, &object_height);
  if (link_flat.empty() || object_flat.empty()) return {closest};
  const std::vector<Vec2> overlap =
      Intersect(Classify(Hull(link_flat)), Classify(Hull(object_flat)), options.tolerance);
  const std::vector<Vec2> corners = Spread(overlap, options.spacing, options.max_points);
  if (corners.size() < 2) return {closest};
  std::vector<ContactPoint> out;
  for (const Vec2& c : corners) {
    ContactPoint cp = closest;
    const Vec3 in_plane = c.x() * u + c.y() * v;
    cp.point = in_plane + object_height * n;
    cp.link_point = in_plane + link_height * n;
    out.push_back(cp);
  }
  return out;
}

}  // namespace graspsim::internal
