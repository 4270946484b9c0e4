// The hand: a kinematic tree of rigid links joined by revolute joints, rooted at the palm,
// with the tendon/spring actuation of docs/design.md section 3 (one tendon, or several).
//
// Frames: the palm link's frame is the hand frame (origin on the palm face, +z the approach
// direction, +x the closing axis of the finger rows). Joint angle 0 = link along the hand's +z;
// positive = flexion toward the palm centre line.
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/types.h"

namespace graspsim {

// Collision/visual geometry of a link, in the link frame.
struct Shape {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type{Type::kBox};
  Pose origin{Pose::Identity()};  // shape frame in the link frame
  Vec3 box_size{Vec3::Zero()};     // full extents (m), kBox
  double radius{0.0};              // kCylinder, kSphere (m)
  double length{0.0};              // kCylinder, along the shape's z (m)
  Mesh mesh;                       // kMesh: vertices in the shape frame (scale applied)

  // The shape as a closed triangle mesh in the link frame (for mass properties and drawing).
  Mesh ToMesh() const;
};

struct Link {
  std::string name;
  int parent_joint{-1};          // index into Hand::joints; -1 for the palm (root)
  std::vector<int> child_joints;
  int finger{-1};                // index into Hand::fingers; -1 for the palm
  std::vector<Shape> shapes;     // collision geometry (URDF <collision>, else <visual>)
  double mass{0.0};              // kg (URDF <inertial>)
  Vec3 com{Vec3::Zero()};        // link frame
  Mat3 inertia{Mat3::Identity() * 1e-6};  // about the com, link-frame axes (kg m^2)
};

struct Joint {
  std::string name;
  int parent_link{-1};
  int child_link{-1};
  Pose origin{Pose::Identity()};  // joint frame in the parent link frame (URDF <origin>)
  Vec3 axis{Vec3::UnitZ()};        // unit, in the joint frame
  double lower{0.0};               // rad
  double upper{0.0};               // rad
  int finger{-1};
  // Actuation (docs/design.md section 3): tau = r alpha - k (theta - theta0).
  double moment_arm{0.0};          // r (m) of the one-tendon form; 0 when the hand has `tendons`
  double stiffness{0.0};           // k (N m / rad)
  double rest{0.0};                // theta0 (rad)
  double damping{0.0};             // N m s / rad, dynamics only
};

// A finger: the joints and links of one subtree hanging from the palm, ordered root first.
struct Finger {
  std::string name;     // name of its first link
  std::vector<int> joints;
  std::vector<int> links;
};

// One tendon of a hand with several (docs/design.md section 4, `tendons:`): its force alpha_t
// gives joint j the torque moment_arm[j] alpha_t.
struct Tendon {
  std::string name;
  double max_force{0.0};  // N, > 0
  VecX moment_arm;        // r_jt per joint (m), 0 at joints the tendon does not pass
};

struct Hand {
  std::string name;
  std::string urdf_path;       // the URDF, or the GraspIt! robot XML
  std::vector<Link> links;     // links[0] is the palm
  std::vector<Joint> joints;   // topological order: a parent joint before its children
  std::vector<Finger> fingers;
  double max_force{0.0};       // maximum tendon force (N); with `tendons`, the largest of theirs
  // Empty: one tendon over every joint with the arms Joint::moment_arm and the scene's
  // quasistatic.tendon_force; else the hand file's tendons (columns of A in A alpha).
  std::vector<Tendon> tendons;
  double torque_ratio{0.0};    // r_distal / r_proximal (0 when not set by the design)
  double stiffness_ratio{0.0}; // k_distal / k_proximal (0 when not set by the design)
  // The robot file's own base frame in the palm frame: a GraspIt! robot's frame, in which its
  // <approachDirection> is given and its poses are written (docs/design.md section 19); identity
  // for a URDF hand, whose palm link frame is the palm frame.
  Pose base_in_palm{Pose::Identity()};
  bool graspit{false};         // read from a GraspIt! robot XML

  int NumJoints() const { return static_cast<int>(joints.size()); }
  int NumLinks() const { return static_cast<int>(links.size()); }
  int LinkIndex(const std::string& name) const;   // -1 if absent
  int JointIndex(const std::string& name) const;  // -1 if absent

  VecX Clamp(const VecX& q) const;               // each joint clamped to its limits
  // The hand file's actuation (core/actuation.h has the forms that take an Actuation value);
  // `alpha` is the common ramp force: each tendon pulls min(alpha, its max_force).
  VecX RestPosture() const;                      // theta0, clamped to limits
  VecX FreePosture(double alpha) const;          // clamp(theta0 + R alpha / k)
  VecX ActuationTorque(double alpha, const VecX& q) const;  // R alpha - k (q - theta0)
  // Joints from the finger's root to `link` inclusive of the link's own joint (GraspIt!'s
  // blocking rule: a contact on the link blocks these).
  std::vector<int> JointsToRoot(int link) const;

  // Sets the hand file's design ratios (core/actuation.h's WithDesignRatios).
  void ApplyDesignRatios(double torque_ratio, double stiffness_ratio);
};

// Link frames in a frame F (the world, or the object frame as the analyses use it), given the
// palm's pose in F and the joint angles: link_poses[l] is link l's frame in F.
void ForwardKinematics(const Hand& hand, const Pose& palm_in_f, const VecX& q,
                       std::vector<Pose>* link_poses);

// Joint j's axis and origin in the frame F of `link_poses` (ForwardKinematics).
void JointAxis(const Hand& hand, const std::vector<Pose>& link_poses, int joint,
                    Vec3* axis, Vec3* origin);

// Jacobian (3 x NumJoints) of the point `point` (frame F of `link_poses`) fixed to `link`: column j is
// z_j x (p - o_j) for the joints between the palm and the link, zero elsewhere.
Mat3X PointJacobian(const Hand& hand, const std::vector<Pose>& link_poses, int link,
                    const Vec3& point);

}  // namespace graspsim
