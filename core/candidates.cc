// Bounding-box grasp candidates (docs/design.md section 6).
#include "core/candidates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace graspsim {
namespace {

// Every link-shape vertex of the hand in posture q, in the palm frame.
std::vector<Vec3> HandVertices(const Hand& hand, const VecX& q) {
  std::vector<Pose> poses;
  ForwardKinematics(hand, Pose::Identity(), q, &poses);
  std::vector<Vec3> out;
  for (int l = 0; l < hand.NumLinks(); ++l)
    for (const Shape& s : hand.links[l].shapes)
      for (const MeshPart& part : s.ToMesh().parts)
        for (const Vec3& v : part.vertices) out.push_back(poses[l] * v);
  return out;
}

// How far the hand reaches along its +z in the rest posture (palm origin to the farthest vertex).
double RestReach(const Hand& hand) {
  double reach = 0.0;
  for (const Vec3& v : HandVertices(hand, hand.RestPosture())) reach = std::max(reach, v.z());
  return reach;
}

// The hand's span: the diagonal of the box around every link shape in the rest posture (m).
double RestSpan(const Hand& hand) {
  BoundingBox box;
  box.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Vec3& v : HandVertices(hand, hand.RestPosture())) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box.min.allFinite() ? box.Size().norm() : 0.0;
}

// Points of a grid `spacing` apart covering `extent` (a double: it may exceed any int).
double GridPoints(double extent, double spacing) { return std::floor(extent / spacing + 1e-9) + 1.0; }

// Grid offsets of GridPoints points `spacing` apart, centred on 0, covering `extent`.
std::vector<double> GridOffsets(double extent, double spacing) {
  const int n = static_cast<int>(GridPoints(extent, spacing));
  std::vector<double> out;
  for (int i = 0; i < n; ++i) out.push_back((i - 0.5 * (n - 1)) * spacing);
  return out;
}

}  // namespace

double HandReach(const Hand& hand, const VecX& q) {
  double reach = 0.0;
  for (const Vec3& v : HandVertices(hand, q)) reach = std::max(reach, v.norm());
  return reach;
}

std::string ReachWarning(const Hand& hand, const SceneObject& object) {
  const double span = RestSpan(hand);
  const double size = object.bbox.Size().norm();
  if (!(span > 0.0) || (size <= kReachRatio * span && size >= span / kReachRatio)) return "";
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "the object (%.3g m across its bounding box) is %s the hand's reach (%.3g m across at rest) by more "
                "than %gx: few candidates can grasp it; check object.scale (mesh units)",
                size, size > span ? "larger than" : "smaller than", span, kReachRatio);
  return object.mesh_path + ": " + buf;
}

double CandidateCount(const Scene& scene, const PlannerOptions& planner) {
  const Vec3 size = scene.object.bbox.Size();
  double count = 0.0;
  for (const std::string& face : planner.faces) {
    const int axis = face[1] - 'x';
    count += GridPoints(size[(axis + 1) % 3], planner.spacing) * GridPoints(size[(axis + 2) % 3], planner.spacing);
  }
  return count * static_cast<double>(planner.rolls_deg.size());
}

std::vector<Candidate> GenerateCandidates(const Scene& scene, const PlannerOptions& planner) {
  const BoundingBox& box = scene.object.bbox;
  const Vec3 centre = box.Center();
  const Vec3 size = box.Size();
  const double back = RestReach(scene.hand) + planner.standoff;
  std::vector<Candidate> out;
  for (const std::string& face : planner.faces) {
    const int axis = face[1] - 'x';
    const double sign = face[0] == '+' ? 1.0 : -1.0;
    // The two in-face axes, in cyclic order after the face's own axis.
    const int u_axis = (axis + 1) % 3, v_axis = (axis + 2) % 3;
    const Vec3 approach = -sign * Vec3::Unit(axis);  // inward normal of the face
    Vec3 face_centre = centre;
    face_centre[axis] = sign > 0 ? box.max[axis] : box.min[axis];
    for (double roll_deg : planner.rolls_deg) {
      const double roll = Deg2Rad(roll_deg);
      const Vec3 u = Vec3::Unit(u_axis);
      const Vec3 x_axis = std::cos(roll) * u + std::sin(roll) * approach.cross(u);
      Pose start = Pose::Identity();
      start.linear().col(0) = x_axis;
      start.linear().col(1) = approach.cross(x_axis);
      start.linear().col(2) = approach;
      for (double du : GridOffsets(size[u_axis], planner.spacing))
        for (double dv : GridOffsets(size[v_axis], planner.spacing)) {
          Candidate c;
          c.id = static_cast<int>(out.size());
          c.face = face;
          c.roll_deg = roll_deg;
          c.approach = approach;
          c.face_point = face_centre + du * Vec3::Unit(u_axis) + dv * Vec3::Unit(v_axis);
          c.start = start;
          c.start.translation() = c.face_point - back * approach;
          c.standoff = planner.standoff;
          out.push_back(c);
        }
    }
  }
  return out;
}

}  // namespace graspsim
