#include "core/hand.h"

#include "core/actuation.h"

#include <algorithm>
#include <limits>

namespace graspsim {

Mesh Shape::ToMesh() const {
  Mesh out;
  switch (type) {
    case Type::kBox: out.parts.push_back(MakeBoxPart(box_size)); break;
    case Type::kCylinder: out.parts.push_back(MakeCylinderPart(radius, length, 24)); break;
    case Type::kSphere: out.parts.push_back(MakeSpherePart(radius, 12, 24)); break;
    case Type::kMesh: out = mesh; break;
  }
  TransformMesh(origin, 1.0, &out);
  return out;
}

int Hand::LinkIndex(const std::string& link_name) const {
  for (int i = 0; i < NumLinks(); ++i)
    if (links[i].name == link_name) return i;
  return -1;
}

int Hand::JointIndex(const std::string& joint_name) const {
  for (int i = 0; i < NumJoints(); ++i)
    if (joints[i].name == joint_name) return i;
  return -1;
}

VecX Hand::Clamp(const VecX& q) const {
  VecX out = q;
  for (int j = 0; j < NumJoints(); ++j) out[j] = std::clamp(q[j], joints[j].lower, joints[j].upper);
  return out;
}

namespace {
// The one-tendon form has no maximum of its own here: its tendon pulls alpha.
constexpr double kUnbounded = std::numeric_limits<double>::infinity();
}  // namespace

VecX Hand::RestPosture() const { return graspsim::RestPosture(*this, HandActuation(*this, kUnbounded)); }

VecX Hand::FreePosture(double alpha) const {
  return graspsim::FreePosture(*this, HandActuation(*this, kUnbounded), alpha);
}

VecX Hand::ActuationTorque(double alpha, const VecX& q) const {
  return graspsim::ActuationTorque(HandActuation(*this, kUnbounded), alpha, q);
}

std::vector<int> Hand::JointsToRoot(int link) const {
  std::vector<int> out;
  for (int l = link; l >= 0 && links[l].parent_joint >= 0;) {
    const int j = links[l].parent_joint;
    out.push_back(j);
    l = joints[j].parent_link;
  }
  std::reverse(out.begin(), out.end());
  return out;
}

void Hand::ApplyDesignRatios(double new_torque_ratio, double new_stiffness_ratio) {
  const Actuation a = WithDesignRatios(*this, HandActuation(*this, 0.0), new_torque_ratio, new_stiffness_ratio);
  torque_ratio = a.torque_ratio;
  stiffness_ratio = a.stiffness_ratio;
  for (int j = 0; j < NumJoints(); ++j) {
    if (tendons.empty()) joints[j].moment_arm = a.moment_arms(j, 0);
    joints[j].stiffness = a.stiffness[j];
  }
  for (size_t t = 0; t < tendons.size(); ++t) tendons[t].moment_arm = a.moment_arms.col(static_cast<int>(t));
}

void ForwardKinematics(const Hand& hand, const Pose& palm_in_f, const VecX& q,
                       std::vector<Pose>* link_poses) {
  link_poses->resize(hand.links.size());
  (*link_poses)[0] = palm_in_f;
  // Joints are stored parent-first, so each parent link pose is ready when its joint comes.
  for (int j = 0; j < hand.NumJoints(); ++j) {
    const Joint& jt = hand.joints[j];
    Pose motion = Pose::Identity();
    motion.linear() = Eigen::AngleAxisd(q[j], jt.axis).toRotationMatrix();
    (*link_poses)[jt.child_link] = (*link_poses)[jt.parent_link] * jt.origin * motion;
  }
}

void JointAxis(const Hand& hand, const std::vector<Pose>& link_poses, int joint, Vec3* axis,
                    Vec3* origin) {
  const Joint& jt = hand.joints[joint];
  // The child link frame coincides with the joint frame (URDF convention).
  const Pose& child = link_poses[jt.child_link];
  *axis = child.linear() * jt.axis;
  *origin = child.translation();
}

Mat3X PointJacobian(const Hand& hand, const std::vector<Pose>& link_poses, int link,
                    const Vec3& point) {
  Mat3X jac = Mat3X::Zero(3, hand.NumJoints());
  for (int j : hand.JointsToRoot(link)) {
    Vec3 axis, origin;
    JointAxis(hand, link_poses, j, &axis, &origin);
    jac.col(j) = axis.cross(point - origin);  // J_ij = z_j x (p_i - o_j)
  }
  return jac;
}

}  // namespace graspsim
