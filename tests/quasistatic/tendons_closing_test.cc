// Algorithm 1 with several tendons: a tendon that reaches its maximum stops its finger while
// another tendon's finger closes on (angles worked by hand), and a hand of four tendons at the
// same maximum gives what the one-tendon hand of the same arms gives.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/candidates.h"
#include "core/hand_io.h"
#include "core/placement.h"
#include "core/scene.h"
#include "quasistatic/analysis_stage.h"
#include "quasistatic/grasp_analysis.h"

namespace graspsim {
namespace {

// Two one-joint fingers in planes y = +0.05 (finger a) and y = -0.05 (finger b), each as the
// finger of finger_scene.h: a 100 mm link of 10 x 10 mm flexing toward -x about -y, limits
// [-0.5, 1.5] rad. The palm's box is kept clear of the object.
std::string TwoFingerUrdf() {
  std::string urdf = R"(<robot name="two_fingers">
    <link name="palm"><collision><origin xyz="0.1 0 -0.03"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>)";
  for (const char* f : {"a", "b"}) {
    const std::string name(f), y = name == "a" ? "0.05" : "-0.05";
    urdf += R"(<link name=")" + name + R"(_link"><inertial><origin xyz="0 0 0.05"/><mass value="0.02"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><origin xyz="0 0 0.05"/><geometry><box size="0.01 0.01 0.1"/></geometry></collision></link>
    <joint name=")" + name + R"(_joint" type="revolute"><parent link="palm"/><child link=")" + name + R"(_link"/>
      <origin xyz="0 )" + y + R"( 0"/><axis xyz="0 -1 0"/><limit lower="-0.5" upper="1.5" effort="1" velocity="1"/></joint>)";
  }
  return urdf + "</robot>";
}

TEST(TendonsClosingTest, TheFingerOfTheWeakTendonStopsAndTheOtherClosesOn) {
  // r = 10 mm and k = 0.1 N m/rad at both joints (0.1 rad per N), rest 0. Tendon a (finger a)
  // pulls at most 2 N, tendon b (finger b) at most 10 N. A wall x <= -0.05 spans y in
  // [-0.08, -0.02]: only finger b can reach it.
  SceneFile scene;
  scene.scene.name = "two_fingers";
  scene.scene.hand = ParseUrdf(TwoFingerUrdf(), "two_fingers.urdf", "palm", ".");
  ASSERT_EQ(scene.scene.hand.NumJoints(), 2);
  const int ja = scene.scene.hand.JointIndex("a_joint"), jb = scene.scene.hand.JointIndex("b_joint");
  for (Joint& jt : scene.scene.hand.joints) {
    jt.stiffness = 0.1;
    jt.rest = 0.0;
  }
  Tendon a{"a", 2.0, VecX::Zero(2)}, b{"b", 10.0, VecX::Zero(2)};
  a.moment_arm[ja] = 0.010;
  b.moment_arm[jb] = 0.010;
  scene.scene.hand.tendons = {a, b};
  scene.scene.hand.max_force = 10.0;
  scene.options.quasistatic.tendon_force = 10.0;
  scene.options.quasistatic.unbalanced_threshold = 100.0;  // the closing geometry is what is looked at
  Mesh wall;
  wall.parts.push_back(MakeBoxPart(Vec3(0.10, 0.06, 0.25)));
  Pose at = Pose::Identity();
  at.translation() = Vec3(-0.10, -0.05, 0.075);
  TransformMesh(at, 1.0, &wall);
  scene.scene.object = MakeSceneObject(wall, 0.2, "wall");

  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_GE(r.events.size(), 1u) << r.message;
  // Finger a: its tendon stops at 2 N, it touches nothing: clamp(0 + 0.010 * 2 / 0.1) = 0.2 rad.
  EXPECT_NEAR(r.final_q[ja], 0.2, 1e-12);
  // Finger b closes on past 2 N until its inner tip corner (-0.005, 0.1) in the link frame meets
  // the wall: 0.005 cos t + 0.1 sin t = 0.05, t = asin(0.05 / R) - atan2(0.005, 0.1),
  // R = |(0.005, 0.1)|: t = 0.4730 rad at alpha_b = t k / r = 4.730 N (above a's 2 N).
  const double R = std::hypot(0.005, 0.1);
  const double t_contact = std::asin(0.05 / R) - std::atan2(0.005, 0.1);
  // Contact tolerance 0.1 mm at a 0.1 m lever: within 1e-3 rad, i.e. 0.01 N of tendon force.
  EXPECT_NEAR(r.final_q[jb], t_contact, 1.5e-3);
  EXPECT_EQ(r.events[0].stage, QsStage::kClosing);
  ASSERT_EQ(r.events[0].new_links.size(), 1u);
  EXPECT_EQ(scene.scene.hand.links[r.events[0].new_links[0]].name, "b_link");
  EXPECT_NEAR(r.events[0].alpha, t_contact / 0.1, 1.5e-2);
  EXPECT_GT(r.events[0].alpha, 2.0);
  // The final QP at both maxima: tendon forces (2, 10) N; one link touching is not a grasp.
  ASSERT_EQ(r.tendon_forces.size(), 2);
  EXPECT_DOUBLE_EQ(r.tendon_forces[0], 2.0);
  EXPECT_DOUBLE_EQ(r.tendon_forces[1], 10.0);
  EXPECT_EQ(r.events.back().stage, QsStage::kFinal);
  EXPECT_EQ(r.outcome, QsOutcome::kTooFewContacts);
  // Finger b's joint carries 0.010 * 10 - 0.1 t at the contact: a force of at least tau / R.
  EXPECT_GE(r.final_unbalanced_force, (0.1 - 0.1 * t_contact) / R * (1 - 1e-3));
}

TEST(TendonsClosingTest, TheWeakTendonsFingerTouchesAndIsBlocked) {
  // The same hand with the wall moved to finger a's side, y in [0.02, 0.08], and tendon a at 5 N:
  // finger a touches at 4.730 N (its tendon then rises on to 5 N against the contact), finger b
  // closes free to clamp(0.010 * 10 / 0.1) = 1.0 rad.
  SceneFile scene;
  scene.scene.name = "two_fingers";
  scene.scene.hand = ParseUrdf(TwoFingerUrdf(), "two_fingers.urdf", "palm", ".");
  const int ja = scene.scene.hand.JointIndex("a_joint"), jb = scene.scene.hand.JointIndex("b_joint");
  for (Joint& jt : scene.scene.hand.joints) jt.stiffness = 0.1;
  Tendon a{"a", 5.0, VecX::Zero(2)}, b{"b", 10.0, VecX::Zero(2)};
  a.moment_arm[ja] = 0.010;
  b.moment_arm[jb] = 0.010;
  scene.scene.hand.tendons = {a, b};
  scene.scene.hand.max_force = 10.0;
  scene.options.quasistatic.tendon_force = 10.0;
  scene.options.quasistatic.unbalanced_threshold = 100.0;
  Mesh wall;
  wall.parts.push_back(MakeBoxPart(Vec3(0.10, 0.06, 0.25)));
  Pose at = Pose::Identity();
  at.translation() = Vec3(-0.10, 0.05, 0.075);
  TransformMesh(at, 1.0, &wall);
  scene.scene.object = MakeSceneObject(wall, 0.2, "wall");
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_GE(r.events.size(), 1u) << r.message;
  const double t_contact = std::asin(0.05 / std::hypot(0.005, 0.1)) - std::atan2(0.005, 0.1);
  EXPECT_NEAR(r.final_q[ja], t_contact, 1.5e-3);
  EXPECT_EQ(scene.scene.hand.links[r.events[0].new_links[0]].name, "a_link");
  EXPECT_NEAR(r.final_q[jb], 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tendon_forces[0], 5.0);
  EXPECT_DOUBLE_EQ(r.tendon_forces[1], 10.0);
  // Finger a's joint carries 0.010 * 5 - 0.1 t: at least tau / R of contact force.
  EXPECT_GE(r.final_unbalanced_force, (0.05 - 0.1 * t_contact) / std::hypot(0.005, 0.1) * (1 - 1e-3));
}

TEST(TendonsClosingTest, FourTendonsAtOneForceEqualTheOneTendonHand) {
  // scenes/mug_tendons.yaml is mug.yaml with one tendon per finger, each at 40 N and with the
  // one-tendon hand's arms: every tendon pulls what the one tendon pulls, so the joint torques
  // and therefore every figure of Algorithm 1 are the same.
  const SceneFile one = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml");
  const SceneFile four = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug_tendons.yaml");
  ASSERT_TRUE(one.scene.hand.tendons.empty());
  ASSERT_EQ(four.scene.hand.tendons.size(), 4u);
  EXPECT_DOUBLE_EQ(four.options.quasistatic.tendon_force, 40.0);
  const std::vector<Candidate> candidates = GenerateCandidates(one.scene, one.options.planner);
  ASSERT_EQ(GenerateCandidates(four.scene, four.options.planner).size(), candidates.size());
  QsWorkspace ws_one(one.scene), ws_four(four.scene);
  int stable = 0, compared = 0;
  for (size_t i = 0; i < candidates.size(); i += 3) {
    const QsResult a = AnalyzeCandidate(one.scene, one.options.quasistatic, candidates[i], SceneActuation(one.scene, one.options), &ws_one).result;
    const QsResult b = AnalyzeCandidate(four.scene, four.options.quasistatic, candidates[i], SceneActuation(four.scene, four.options), &ws_four).result;
    ++compared;
    stable += IsStable(a);
    EXPECT_EQ(OutcomeName(a.outcome), std::string(OutcomeName(b.outcome))) << "candidate " << i;
    ASSERT_EQ(a.final_q.size(), b.final_q.size());
    EXPECT_LE((a.final_q - b.final_q).lpNorm<Eigen::Infinity>(), 1e-12) << "candidate " << i;
    EXPECT_NEAR(a.quality, b.quality, 1e-9) << "candidate " << i;
    EXPECT_NEAR(a.epsilon, b.epsilon, 1e-9) << "candidate " << i;
    ASSERT_EQ(a.events.size(), b.events.size()) << "candidate " << i;
    for (size_t e = 0; e < a.events.size(); ++e) EXPECT_NEAR(a.events[e].alpha, b.events[e].alpha, 1e-12);
    EXPECT_EQ(a.contacts.size(), b.contacts.size()) << "candidate " << i;
    // Four tendon forces, each the one tendon's where the analysis ended.
    ASSERT_EQ(b.tendon_forces.size(), 4);
    for (int t = 0; t < 4; ++t) EXPECT_DOUBLE_EQ(b.tendon_forces[t], a.tendon_forces[0]);
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(stable, 0);  // the comparison covers stable grasps too
}

}  // namespace
}  // namespace graspsim
