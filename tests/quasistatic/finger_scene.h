// A one- or two-joint finger on a palm, for closing tests whose answers can be worked out by hand.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/hand_io.h"
#include "core/scene.h"

namespace graspsim::test {

// A palm (kept clear of the objects) and one finger in the xz-plane flexing toward -x:
// proximal 100 mm and, if `two_joints`, a 50 mm distal; links 10 x 10 mm boxes.
// Proximal r = 10 mm, k = 0.1 N m/rad (0.1 rad per N); distal r = 6 mm, k = 0.06 (0.1 rad/N).
inline std::string FingerUrdf(bool two_joints) {
  std::string urdf = R"(<robot name="finger">
    <link name="palm"><collision><origin xyz="0.1 0 -0.03"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
    <link name="proximal"><inertial><origin xyz="0 0 0.05"/><mass value="0.02"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><origin xyz="0 0 0.05"/><geometry><box size="0.01 0.01 0.1"/></geometry></collision></link>
    <joint name="j_proximal" type="revolute"><parent link="palm"/><child link="proximal"/><axis xyz="0 -1 0"/>
      <limit lower="-0.5" upper="1.5" effort="1" velocity="1"/></joint>)";
  if (two_joints)
    urdf += R"(<link name="distal"><inertial><origin xyz="0 0 0.025"/><mass value="0.01"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><origin xyz="0 0 0.025"/><geometry><box size="0.01 0.01 0.05"/></geometry></collision></link>
    <joint name="j_distal" type="revolute"><parent link="proximal"/><child link="distal"/><origin xyz="0 0 0.1"/><axis xyz="0 -1 0"/>
      <limit lower="0" upper="1.0" effort="1" velocity="1"/></joint>)";
  return urdf + "</robot>";
}

// The finger of FingerUrdf before an object made of axis-aligned boxes {min, max} (one convex part
// each, 0.2 kg in all), at tendon force `tendon_force`.
inline SceneFile FingerSceneOfBoxes(bool two_joints, const std::vector<std::pair<Vec3, Vec3>>& boxes, double tendon_force) {
  SceneFile scene;
  scene.scene.name = "finger";
  scene.scene.hand = ParseUrdf(FingerUrdf(two_joints), "finger.urdf", "palm", ".");
  for (Joint& jt : scene.scene.hand.joints) {
    const bool proximal = jt.name == "j_proximal";
    jt.moment_arm = proximal ? 0.010 : 0.006;
    jt.stiffness = proximal ? 0.1 : 0.06;
    jt.rest = 0.0;
  }
  scene.scene.hand.max_force = tendon_force;
  Mesh object;
  for (const auto& [box_min, box_max] : boxes) {
    Mesh box;
    box.parts.push_back(MakeBoxPart(box_max - box_min));
    Pose shift = Pose::Identity();
    shift.translation() = 0.5 * (box_min + box_max);
    TransformMesh(shift, 1.0, &box);
    object.parts.push_back(box.parts[0]);
  }
  scene.scene.object = MakeSceneObject(object, 0.2, "box");
  scene.options.quasistatic.tendon_force = tendon_force;
  scene.options.quasistatic.unbalanced_threshold = 100.0;  // these tests look at the closing geometry
  return scene;
}

// FingerSceneOfBoxes with one box.
inline SceneFile FingerScene(bool two_joints, const Vec3& box_min, const Vec3& box_max, double tendon_force) {
  return FingerSceneOfBoxes(two_joints, {{box_min, box_max}}, tendon_force);
}

}  // namespace graspsim::test
