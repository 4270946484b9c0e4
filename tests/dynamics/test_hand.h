// Test models for the dynamics suite: an SDM-like hand built in code (the numbers of
// scenes/hands/sdm.urdf + sdm.yaml, docs/design.md section 4) and box objects.
#pragma once

#include <cstdlib>
#include <string>

#include "core/hand.h"
#include "core/mesh.h"
#include "core/scene.h"

namespace graspsim {
namespace testing_dyn {

// Solid box link inertia about its centre.
inline Mat3 BoxInertia(double mass, const Vec3& size) {
  const Vec3 s2 = size.cwiseProduct(size);
  return Vec3(mass / 12.0 * (s2.y() + s2.z()), mass / 12.0 * (s2.x() + s2.z()),
              mass / 12.0 * (s2.x() + s2.y())).asDiagonal();
}

inline Link BoxLink(const std::string& name, const Vec3& size, const Vec3& centre, double mass) {
  Link link;
  link.name = name;
  Shape box;
  box.type = Shape::Type::kBox;
  box.box_size = size;
  box.origin.translation() = centre;
  link.shapes.push_back(box);
  link.mass = mass;
  link.com = centre;
  link.inertia = BoxInertia(mass, size);
  return link;
}

// 4 fingers x 2 revolute joints: rows at x = +-40 mm (y = +38.1/-12.7 on +x, +12.7/-38.1 on -x),
// proximal 70 mm and distal 50 mm boxes 15 mm (x) by 17 mm (y), 20 g; palm 110 x 100 x 20 mm at
// z in [-0.02, 0]; rest -35/+45 deg; r_p 10 mm, k_p 0.25 N m/rad, ratios 0.6/0.6.
inline Hand MakeSdmHand() {
  Hand hand;
  hand.name = "sdm_test";
  hand.max_force = 40.0;
  hand.links.push_back(BoxLink("palm", Vec3(0.110, 0.100, 0.020), Vec3(0, 0, -0.010), 0.2));
  const double xs[4] = {0.04, 0.04, -0.04, -0.04};
  const double ys[4] = {0.0381, -0.0127, 0.0127, -0.0381};
  for (int f = 0; f < 4; ++f) {
    const std::string name = "f" + std::to_string(f + 1);
    const Vec3 axis(0.0, xs[f] > 0 ? -1.0 : 1.0, 0.0);  // flexion toward the centre line
    Finger finger;
    finger.name = name + "_proximal";
    for (int k = 0; k < 2; ++k) {
      const bool proximal = k == 0;
      const double length = proximal ? 0.070 : 0.050;
      Link link = BoxLink(name + (proximal ? "_proximal" : "_distal"), Vec3(0.015, 0.017, length),
                          Vec3(0, 0, 0.5 * length), 0.02);
      link.finger = f;
      Joint joint;
      joint.name = link.name;
      joint.parent_link = proximal ? 0 : hand.NumLinks() - 1;
      joint.child_link = hand.NumLinks();
      joint.origin.translation() = proximal ? Vec3(xs[f], ys[f], 0.0) : Vec3(0, 0, 0.070);
      joint.axis = axis;
      joint.lower = Deg2Rad(proximal ? -40.0 : 0.0);
      joint.upper = Deg2Rad(proximal ? 100.0 : 110.0);
      joint.finger = f;
      joint.moment_arm = proximal ? 0.010 : 0.006;
      joint.stiffness = proximal ? 0.25 : 0.15;
      joint.rest = Deg2Rad(proximal ? -35.0 : 45.0);
      joint.damping = 0.002;
      link.parent_joint = hand.NumJoints();
      hand.links[joint.parent_link].child_joints.push_back(hand.NumJoints());
      finger.joints.push_back(hand.NumJoints());
      finger.links.push_back(joint.child_link);
      hand.links.push_back(link);
      hand.joints.push_back(joint);
    }
    hand.fingers.push_back(finger);
  }
  hand.torque_ratio = 0.6;
  hand.stiffness_ratio = 0.6;
  return hand;
}

// A scene with `hand` and a box object of `size` and `mass` (object frame at the box centre,
// object pose the identity), friction `mu`, the default protocol.
inline SceneFile MakeBoxScene(const Hand& hand, const Vec3& size, double mass, double mu) {
  SceneFile scene;
  scene.scene.name = "box_test";
  scene.scene.hand = hand;
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(size));
  scene.scene.object = MakeSceneObject(mesh, mass, "box_test");
  scene.scene.contact.friction = mu;
  return scene;
}

// Palm pose (object frame) with the hand's +z along `approach`, +x along `closing`, and the
// palm origin at `origin`.
// A scene whose object frame is neither at its com nor along its principal axes: two boxes
// (40 x 60 x 100 mm and 20 x 20 x 50 mm beside it), turned and moved, 0.3 kg, posed in the world.
inline SceneFile MakeTwoBoxScene(const Hand& hand) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(0.04, 0.06, 0.10), "a"));
  MeshPart b = MakeBoxPart(Vec3(0.02, 0.02, 0.05), "b");
  for (Vec3& v : b.vertices) v += Vec3(0.03, 0.0, 0.02);
  mesh.parts.push_back(b);
  TransformMesh(PoseFromXyzRpy(Vec3(0.01, -0.02, 0.03), Vec3(0.3, -0.5, 0.8)), 1.0, &mesh);
  SceneFile scene;
  scene.scene.hand = hand;
  scene.scene.object = MakeSceneObject(mesh, 0.3, "two_boxes");
  scene.scene.object.pose = PoseFromXyzRpy(Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, -0.4));
  return scene;
}

inline Pose PalmPose(const Vec3& approach, const Vec3& closing, const Vec3& origin) {
  Pose p = Pose::Identity();
  p.linear().col(0) = closing.normalized();
  p.linear().col(2) = approach.normalized();
  p.linear().col(1) = p.linear().col(2).cross(p.linear().col(0));
  p.translation() = origin;
  return p;
}

// True under the sanitizer builds (about 10x slower): long runs are skipped there.
inline bool Sanitized() {
  const char* v = std::getenv("GRASPSIM_SANITIZED");
  return v && std::string(v) == "1";
}

}  // namespace testing_dyn
}  // namespace graspsim
