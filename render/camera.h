// A pinhole camera, its view and projection matrices (the very matrices the renderer loads into
// GL), world-to-pixel projection, and automatic framing of boxes and point sets.
//
// Pixel coordinates: x to the right, y down, (0, 0) the top-left corner of the image; pixel
// (i, j) covers [i, i + 1) x [j, j + 1), so its centre is (i + 0.5, j + 0.5).
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/types.h"

namespace graspsim {

using Mat4 = Eigen::Matrix4d;
using Vec2 = Eigen::Vector2d;

struct Camera {
  Vec3 eye{0.6, -0.8, 0.5};    // camera centre, world (m)
  Vec3 target{0.0, 0.0, 0.0};  // point on the optical axis, world (m)
  Vec3 up{0.0, 0.0, 1.0};      // world direction that appears upward (need not be orthogonal)
  double fov_y_deg{30.0};      // vertical field of view (deg)
  double near_clip{0.01};      // distance of the near plane from the eye (m), > 0
  double far_clip{20.0};       // distance of the far plane (m), > near_clip

  // False (with the reason) for a degenerate camera: eye == target, up parallel to the view
  // direction, fov outside (0, 180), bad clip distances.
  bool IsValid(std::string* error) const;
};

// World -> eye transform (gluLookAt convention: the camera looks down its -z, y up).
Mat4 ViewMatrix(const Camera& camera);
// Eye -> clip transform (gluPerspective convention) for an image of aspect width / height.
Mat4 ProjectionMatrix(const Camera& camera, double aspect);

// Projects a world point into a width x height image. Returns false (pixel untouched) when the
// point is not in front of the camera (behind or on the eye plane); points off the image still
// project.
bool ProjectToPixel(const Camera& camera, int width, int height, const Vec3& world, Vec2* pixel);

// Direction from which the scene is seen: the eye lies along
// (cos(el) cos(az), cos(el) sin(az), sin(el)) from the target, world z up.
struct ViewDirection {
  double azimuth_deg{-60.0};
  double elevation_deg{25.0};
};

// Named views: "front" (eye on -y, x to the right, z up), "back" (+y), "side" or "right"
// (eye on +x, y to the right), "left" (-x), "top" (eye on +z, x right, y up), "bottom",
// "iso" (az -45, el 35.26: the isometric view from the -x -y +z octant), "three_quarter"
// (az -60, el 25). Throws std::invalid_argument listing the names for any other.
ViewDirection NamedView(const std::string& name);
// The names NamedView accepts.
std::vector<std::string> NamedViewNames();

struct FramingOptions {
  double fov_y_deg{30.0};  // vertical field of view of the camera made (deg)
  double margin{0.08};     // fraction of the half-width/half-height left empty on each side
};

// A camera looking at the centre of `points` from `view`, as close as it can be while every
// point projects inside the image of aspect width / height with the margin, and near/far clip
// planes that bracket the points. The up vector is world z, or world y when looking along z.
// Throws std::invalid_argument for no points, aspect <= 0 or margin outside [0, 0.9).
Camera FramePoints(const std::vector<Vec3>& points, const ViewDirection& view, double aspect,
                   const FramingOptions& options = {});
// Same, for the 8 corners of `box` (given in the world frame).
Camera FrameBox(const BoundingBox& box, const ViewDirection& view, double aspect,
                const FramingOptions& options = {});
// The 8 corners of a box, transformed by `pose`.
std::vector<Vec3> BoxCorners(const BoundingBox& box, const Pose& pose = Pose::Identity());

}  // namespace graspsim
