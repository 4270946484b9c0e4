// The pad hand of the analytic cases (tests/dynamics/analytic_test.cc, and the same cases in DART
// in dynamics/bench/bench_dart.cpp): levers of length kLever on joints at x = +-kJointX about -+y,
// each ending in a pad of two spheres (radius kPadRadius, at y = +-kPadSpread in the link frame)
// whose centres lie at z = kLever, so a pad's normal force F along x gives the joint torque
// F kLever exactly and a force along y (the joint axis) gives none; and the pinch built on it.
#pragma once

#include <string>

#include "core/placement.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace testing_dyn {

constexpr double kJointX = 0.04;
constexpr double kLever = 0.08;
constexpr double kPadRadius = 0.005;
constexpr double kPadSpread = 0.01;
constexpr double kMomentArm = 0.01;

inline Hand MakePadHand(int fingers, bool palm_shape) {
  Hand hand;
  hand.name = "pads";
  hand.max_force = 100.0;
  Link palm = BoxLink("palm", Vec3(0.2, 0.1, 0.02), Vec3(0, 0, -0.01), 0.2);
  if (!palm_shape) palm.shapes.clear();
  hand.links.push_back(palm);
  for (int f = 0; f < fingers; ++f) {
    const double x = f == 0 ? kJointX : -kJointX;
    Link link = BoxLink("lever" + std::to_string(f), Vec3(0.01, 0.01, kLever), Vec3(0, 0, 0.5 * kLever), 0.02);
    link.shapes.clear();
    for (int s = 0; s < 2; ++s) {
      Shape sphere;
      sphere.type = Shape::Type::kSphere;
      sphere.radius = kPadRadius;
      sphere.origin.translation() = Vec3(0, s == 0 ? kPadSpread : -kPadSpread, kLever);
      link.shapes.push_back(sphere);
    }
    link.finger = f;
    link.parent_joint = f;
    Joint joint;
    joint.name = link.name;
    joint.parent_link = 0;
    joint.child_link = f + 1;
    joint.origin.translation() = Vec3(x, 0, 0);
    joint.axis = Vec3(0, x > 0 ? -1.0 : 1.0, 0);  // positive angles turn the pad toward x = 0
    joint.lower = -0.6;
    joint.upper = 0.6;
    joint.finger = f;
    joint.moment_arm = kMomentArm;
    joint.stiffness = 0.0;
    joint.rest = 0.0;
    joint.damping = 0.002;
    hand.links[0].child_joints.push_back(f);
    Finger finger;
    finger.name = link.name;
    finger.joints.push_back(f);
    finger.links.push_back(f + 1);
    hand.links.push_back(link);
    hand.joints.push_back(joint);
    hand.fingers.push_back(finger);
  }
  return hand;
}

// The hand placed with its palm at `palm`, every joint at 0.
inline Placement PadPlacement(const Scene& scene, const Pose& palm) {
  Placement p;
  p.contact = true;
  p.palm_in_object = palm;
  p.q = VecX::Zero(scene.hand.NumJoints());
  return p;
}

// The pinch: gravity along the joint axes, the box (mass kPinchMass) between the two pads,
// which touch it at q = 0. Hand x = world x, hand y = world z, hand z = world -y.
constexpr double kPinchMass = 0.1;
inline Vec3 PinchBox() { return Vec3(2.0 * (kJointX - kPadRadius), 0.04, 0.04); }
inline Pose PinchPalm() { return PalmPose(/*approach=*/-Vec3::UnitY(), /*closing=*/Vec3::UnitX(), Vec3(0, kLever, 0)); }

// Tendon force giving each pad the normal force `force`.
inline double TendonFor(double force) { return force * kLever / kMomentArm; }

}  // namespace testing_dyn
}  // namespace graspsim
