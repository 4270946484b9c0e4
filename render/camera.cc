#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace graspsim {
namespace {

struct CameraBasis {
  Vec3 right, up, back;  // eye-frame x, y, z in world coordinates (the camera looks along -back)
};

CameraBasis BasisOf(const Vec3& eye, const Vec3& target, const Vec3& up) {
  CameraBasis b;
  b.back = (eye - target).normalized();
  b.right = up.cross(b.back).normalized();
  b.up = b.back.cross(b.right);
  return b;
}

Vec3 DirectionOf(const ViewDirection& view) {
  const double az = Deg2Rad(view.azimuth_deg), el = Deg2Rad(view.elevation_deg);
  return Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

// World z, or world y when the view is (nearly) along z.
Vec3 UpFor(const Vec3& direction) {
  return std::abs(direction.z()) > 0.999 ? Vec3::UnitY() : Vec3::UnitZ();
}

}  // namespace

bool Camera::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite()) return fail("camera: not finite");
  const Vec3 d = target - eye;
  if (d.norm() < 1e-12) return fail("camera: eye and target coincide");
  if (up.norm() < 1e-12 || d.normalized().cross(up.normalized()).norm() < 1e-9) {
    return fail("camera: up is zero or parallel to the view direction");
  }
  if (!(fov_y_deg > 0.0 && fov_y_deg < 180.0)) return fail("camera: fov_y_deg outside (0, 180)");
  if (!(near_clip > 0.0 && far_clip > near_clip)) {
    return fail("camera: need 0 < near_clip < far_clip");
  }
  return true;
}

Mat4 ViewMatrix(const Camera& camera) {
  const CameraBasis b = BasisOf(camera.eye, camera.target, camera.up);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = b.right.transpose();
  m.block<1, 3>(1, 0) = b.up.transpose();
  m.block<1, 3>(2, 0) = b.back.transpose();
  m(0, 3) = -b.right.dot(camera.eye);
  m(1, 3) = -b.up.dot(camera.eye);
  m(2, 3) = -b.back.dot(camera.eye);
  return m;
}

Mat4 ProjectionMatrix(const Camera& camera, double aspect) {
  const double f = 1.0 / std::tan(0.5 * Deg2Rad(camera.fov_y_deg));
  const double n = camera.near_clip, fa = camera.far_clip;
  Mat4 m = Mat4::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2.0 * fa * n / (n - fa);
  m(3, 2) = -1.0;
  return m;
}

bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& world, Vec2* pixel) {
  const Eigen::Vector4d eye_point = ViewMatrix(camera) * world.homogeneous();
  if (eye_point.z() >= 0.0) return false;  // on or behind the eye plane
  const Eigen::Vector4d clip =
      ProjectionMatrix(camera, static_cast<double>(width) / height) * eye_point;
  const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
  // GL viewport transform, then flip y so that row 0 is the top row.
  *pixel = Vec2(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
  return true;
}

ViewDirection NamedView(const std::string& name) {
  if (name == "front") return {-90.0, 0.0};
  if (name == "back") return {90.0, 0.0};
  if (name == "side" || name == "right") return {0.0, 0.0};
  if (name == "left") return {180.0, 0.0};
  if (name == "top") return {-90.0, 90.0};
  if (name == "bottom") return {-90.0, -90.0};
  if (name == "iso") return {-135.0, Rad2Deg(std::atan(1.0 / std::sqrt(2.0)))};
  if (name == "three_quarter") return {-60.0, 25.0};
  std::string names;
  for (const auto& n : NamedViewNames()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown view '" + name + "' (known: " + names + ")");
}

std::vector<std::string> NamedViewNames() {
  return {"front", "back", "side", "right", "left", "top", "bottom", "iso", "three_quarter"};
}

Camera FramePoints(const std::vector<Vec3>& points, const ViewDirection& view, double aspect,
                   const FramingOptions& options) {
  if (points.empty()) throw std::invalid_argument("FramePoints: no points");
  if (!(aspect > 0.0)) throw std::invalid_argument("FramePoints: aspect must be > 0");
  if (!(options.margin >= 0.0 && options.margin < 0.9)) {
    throw std::invalid_argument("FramePoints: margin must be in [0, 0.9)");
  }
  if (!(options.fov_y_deg > 0.0 && options.fov_y_deg < 180.0)) {
    throw std::invalid_argument("FramePoints: fov_y_deg must be in (0, 180)");
  }
  const Vec3 d = DirectionOf(view);
  const Vec3 up = UpFor(d);
  const CameraBasis b = BasisOf(d, Vec3::Zero(), up);
  const double tan_y = std::tan(0.5 * Deg2Rad(options.fov_y_deg)) * (1.0 - options.margin);
  const double tan_x = tan_y * aspect;

  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double size = std::max((hi - lo).norm(), 1e-6);

  // Smallest distance D along d from `centre` at which every point fits: a point at
  // (x, y, z) in the camera basis (relative to the centre) projects to x / (D - z).
  auto fit_distance = [&](const Vec3& centre) {
    double dist = 0.0;
    for (const Vec3& p : points) {
      const Vec3 q = p - centre;
      const double z = q.dot(b.back);
      dist = std::max({dist, z + std::abs(q.dot(b.right)) / tan_x,
                       z + std::abs(q.dot(b.up)) / tan_y, z + 1e-3 * size});
    }
    return dist;
  };
  // Perspective makes the fitted picture lopsided: slide the centre across the view until the
  // projected extents are centred (a few fixed-point steps), then fit once more.
  Vec3 centre = 0.5 * (lo + hi);
  for (int iter = 0; iter < 4; ++iter) {
    const double dist = fit_distance(centre);
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const Vec3& p : points) {
      const Vec3 q = p - centre;
      const double depth = dist - q.dot(b.back);
      xmin = std::min(xmin, q.dot(b.right) / depth);
      xmax = std::max(xmax, q.dot(b.right) / depth);
      ymin = std::min(ymin, q.dot(b.up) / depth);
      ymax = std::max(ymax, q.dot(b.up) / depth);
    }
    centre += dist * (0.5 * (xmin + xmax) * b.right + 0.5 * (ymin + ymax) * b.up);
  }
  const double dist = fit_distance(centre);

  double zmin = 1e300, zmax = -1e300;
  for (const Vec3& p : points) {
    const double depth = dist - (p - centre).dot(b.back);
    zmin = std::min(zmin, depth);
    zmax = std::max(zmax, depth);
  }
  Camera camera;
  camera.target = centre;
  camera.eye = centre + dist * d;
  camera.up = up;
  camera.fov_y_deg = options.fov_y_deg;
  camera.near_clip = std::max(0.5 * zmin, 1e-4 * size);
  camera.far_clip = std::max(zmax * 1.5 + 0.5 * size, camera.near_clip * 2.0);
  return camera;
}

Camera FrameBox(const BoundingBox& box, const ViewDirection& view, double aspect,
                const FramingOptions& options) {
  return FramePoints(BoxCorners(box), view, aspect, options);
}

std::vector<Vec3> BoxCorners(const BoundingBox& box, const Pose& pose) {
  std::vector<Vec3> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Vec3 c((i & 1) ? box.max.x() : box.min.x(), (i & 2) ? box.max.y() : box.min.y(),
                 (i & 4) ? box.max.z() : box.min.z());
    corners.push_back(pose * c);
  }
  return corners;
}

}  // namespace graspsim
