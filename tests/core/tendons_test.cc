// Hands with several tendons: the hand YAML's `tendons:` (values, defaults, each bad input), the
// scene's tendon_force beside them, and the joint torques R alpha - K (q - q0) worked by hand.
#include <gtest/gtest.h>

#include <string>

#include "core/actuation.h"
#include "core/error.h"
#include "core/hand_io.h"
#include "core/scene.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

// The shipped SDM hand's URDF under a hand YAML whose actuation is `actuation` (YAML text).
std::string SdmHandYaml(const std::string& actuation) {
  return "urdf: " + test::SourcePath("scenes/hands/sdm.urdf") + "\npalm: palm\n" + actuation;
}

// The eight joints' springs, the proximal ones' given, the distal ones' from the design ratios.
const char* kJoints = R"(design: {torque_ratio: 0.6, stiffness_ratio: 0.5}
joints:
  f1_proximal: {stiffness: 0.25, rest_deg: -35}
  f1_distal: {rest_deg: 45}
  f2_proximal: {stiffness: 0.25, rest_deg: -35}
  f2_distal: {rest_deg: 45}
  f3_proximal: {stiffness: 0.20, rest_deg: -35}
  f3_distal: {rest_deg: 45}
  f4_proximal: {stiffness: 0.25, rest_deg: -35}
  f4_distal: {rest_deg: 45}
)";

TEST(TendonsTest, HandYamlValuesAndDefaults) {
  test::TempDir dir;
  const std::string path = dir.Write("hand.yaml", SdmHandYaml(std::string(kJoints) + R"(tendons:
  - {name: row_a, max_force: 30, moment_arms: {f1_proximal: 0.010, f2_proximal: 0.008}}
  - moment_arms: {f3_proximal: 0.012, f4_proximal: -0.002}
)"));
  const Hand hand = LoadHand(path);
  ASSERT_EQ(hand.tendons.size(), 2u);
  EXPECT_EQ(hand.tendons[0].name, "row_a");
  EXPECT_DOUBLE_EQ(hand.tendons[0].max_force, 30.0);
  EXPECT_EQ(hand.tendons[1].name, "tendon1");          // default name: tendon<index>
  EXPECT_DOUBLE_EQ(hand.tendons[1].max_force, 40.0);   // default max force
  EXPECT_DOUBLE_EQ(hand.max_force, 40.0);              // the largest of the two
  auto arm = [&](int t, const char* joint) { return hand.tendons[t].moment_arm[hand.JointIndex(joint)]; };
  EXPECT_DOUBLE_EQ(arm(0, "f1_proximal"), 0.010);
  EXPECT_DOUBLE_EQ(arm(0, "f2_proximal"), 0.008);
  EXPECT_NEAR(arm(0, "f1_distal"), 0.6 * 0.010, 1e-15);  // the design's torque ratio, per tendon
  EXPECT_NEAR(arm(0, "f2_distal"), 0.6 * 0.008, 1e-15);
  EXPECT_DOUBLE_EQ(arm(0, "f3_proximal"), 0.0);           // joints not listed: 0
  EXPECT_DOUBLE_EQ(arm(0, "f3_distal"), 0.0);
  EXPECT_DOUBLE_EQ(arm(1, "f1_proximal"), 0.0);
  EXPECT_DOUBLE_EQ(arm(1, "f3_proximal"), 0.012);
  EXPECT_NEAR(arm(1, "f3_distal"), 0.0072, 1e-15);
  EXPECT_DOUBLE_EQ(arm(1, "f4_proximal"), -0.002);
  EXPECT_NEAR(hand.joints[hand.JointIndex("f3_distal")].stiffness, 0.10, 1e-15);  // 0.5 x 0.20
  for (const Joint& jt : hand.joints) EXPECT_EQ(jt.moment_arm, 0.0) << jt.name;   // no one-tendon arms

  // The actuation: R is 8 x 2, max forces (30, 40); the scene's tendon_force is not used.
  const Actuation a = HandActuation(hand, 12.0);
  ASSERT_EQ(a.NumTendons(), 2);
  EXPECT_EQ(a.tendon_names, (std::vector<std::string>{"row_a", "tendon1"}));
  EXPECT_DOUBLE_EQ(a.max_forces[0], 30.0);
  EXPECT_DOUBLE_EQ(a.RampEnd(), 40.0);
  EXPECT_DOUBLE_EQ(a.moment_arms(hand.JointIndex("f3_proximal"), 1), 0.012);
  // The ramp at 35 N: row_a at its 30 N maximum, tendon1 at 35 N.
  const VecX alpha = a.TendonForces(35.0);
  EXPECT_DOUBLE_EQ(alpha[0], 30.0);
  EXPECT_DOUBLE_EQ(alpha[1], 35.0);
  // Free posture there: f1_proximal -35 deg + 0.010 * 30 / 0.25 = -35 deg + 1.2 rad; f3_proximal
  // -35 deg + 0.012 * 35 / 0.20 = -35 deg + 2.1 rad (85.3 deg); f3_distal 45 deg +
  // 0.0072 * 35 / 0.10 = 45 deg + 2.52 rad, clamped to its 110 deg limit.
  const VecX q = hand.FreePosture(35.0);
  EXPECT_NEAR(q[hand.JointIndex("f1_proximal")], Deg2Rad(-35) + 1.2, 1e-12);
  EXPECT_NEAR(q[hand.JointIndex("f3_proximal")], Deg2Rad(-35) + 2.1, 1e-12);
  EXPECT_NEAR(q[hand.JointIndex("f3_distal")], Deg2Rad(110), 1e-5);
}

TEST(TendonsTest, JointTorquesOfTwoTendons) {
  // Two joints, two tendons: R = [[0.010, 0.004], [0, 0.006]], max (5, 20) N, k (0.2, 0.1),
  // theta0 (0.1, 0.2). At ramp force 10 N: alpha = (5, 10) and at q = (0.3, 0.5)
  //   tau_0 = 0.010 * 5 + 0.004 * 10 - 0.2 (0.3 - 0.1) = 0.05 + 0.04 - 0.04 = 0.05 N m
  //   tau_1 = 0 * 5 + 0.006 * 10 - 0.1 (0.5 - 0.2)     = 0.06 - 0.03       = 0.03 N m
  Actuation a;
  a.moment_arms.resize(2, 2);
  a.moment_arms << 0.010, 0.004, 0.0, 0.006;
  a.max_forces = VecX(Eigen::Vector2d(5.0, 20.0));
  a.tendon_names = {"a", "b"};
  a.stiffness = VecX(Eigen::Vector2d(0.2, 0.1));
  a.rest = VecX(Eigen::Vector2d(0.1, 0.2));
  a.damping = VecX::Zero(2);
  const VecX q = VecX(Eigen::Vector2d(0.3, 0.5));
  const VecX tau = ActuationTorque(a, 10.0, q);
  EXPECT_NEAR(tau[0], 0.05, 1e-15);
  EXPECT_NEAR(tau[1], 0.03, 1e-15);
  // The vector form with any alpha: (2, 3) N gives 0.02 + 0.012 - 0.04 = -0.008 and 0.018 - 0.03 = -0.012.
  const VecX tau2 = ActuationTorque(a, VecX(Eigen::Vector2d(2.0, 3.0)), q);
  EXPECT_NEAR(tau2[0], -0.008, 1e-15);
  EXPECT_NEAR(tau2[1], -0.012, 1e-15);
  // Past both maxima (ramp 25 N): alpha = (5, 20): 0.05 + 0.08 - 0.04 = 0.09 and 0.12 - 0.03 = 0.09.
  const VecX tau3 = ActuationTorque(a, 25.0, q);
  EXPECT_NEAR(tau3[0], 0.09, 1e-15);
  EXPECT_NEAR(tau3[1], 0.09, 1e-15);
}

// Loads a hand YAML of the given text; returns the InputError's message ("" when it loads).
std::string LoadError(const test::TempDir& dir, const std::string& text, std::string* file = nullptr) {
  const std::string path = dir.Write("bad_hand.yaml", text);
  try {
    LoadHand(path);
  } catch (const InputError& e) {
    if (file) *file = e.file();
    return e.what();
  }
  return "";
}

TEST(TendonsTest, EachBadInputNamesTheHandFileAndTheKey) {
  test::TempDir dir;
  const std::string joints = kJoints;
  struct Case {
    std::string tendons;  // the `tendons:` block (or other keys)
    std::string expect;   // in the message
  };
  const Case cases[] = {
      {"tendons:\n  - {name: a, moment_arms: {f9_proximal: 0.01}}\n", "'tendons[0].moment_arms.f9_proximal'"},
      {"tendons:\n  - {name: a, max_force: 0, moment_arms: {f1_proximal: 0.01}}\n", "'tendons[0].max_force': must be positive"},
      {"tendons:\n  - {name: a, max_force: -5, moment_arms: {f1_proximal: 0.01}}\n", "'tendons[0].max_force': must be positive"},
      {"tendons:\n  - {name: a, moment_arms: {f1_proximal: 0.01}}\n  - {name: a, moment_arms: {f2_proximal: 0.01}}\n",
       "'tendons[1].name': 'a' names two tendons"},
      {"tendons: []\n", "'tendons': lists no tendon"},
      {"tendons: {a: 1}\n", "'tendons': must be a list"},
      {"tendons:\n  - {name: a, moment_arms: {}}\n", "'tendons[0].moment_arms': lists no joint"},
      {"tendons:\n  - {name: a}\n", "'tendons[0].moment_arms': missing required key"},
      {"tendons:\n  - {name: a, moment_arms: {f1_distal: 0.01}}\n", "'tendons[0].moment_arms.f1_distal': is set by design"},
      {"tendons:\n  - {name: a, pulley: 3, moment_arms: {f1_proximal: 0.01}}\n", "pulley"},
      {"max_force: 30\ntendons:\n  - {name: a, moment_arms: {f1_proximal: 0.01}}\n", "'max_force': is given per tendon"},
  };
  for (const Case& c : cases) {
    std::string file;
    const std::string message = LoadError(dir, SdmHandYaml(joints + c.tendons), &file);
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.tendons << " -> " << message;
    EXPECT_NE(file.find("bad_hand.yaml"), std::string::npos) << message;
  }
  // A joint with a moment arm in both forms.
  std::string both = joints;
  const std::string from = "f2_proximal: {stiffness";
  both.replace(both.find(from), from.size(), "f2_proximal: {moment_arm: 0.01, stiffness");
  const std::string message = LoadError(dir, SdmHandYaml(both + "tendons:\n  - {name: a, moment_arms: {f2_proximal: 0.01}}\n"));
  EXPECT_NE(message.find("'joints.f2_proximal.moment_arm': is given under 'tendons'"), std::string::npos) << message;
  // The one-tendon form without tendons still needs each root joint's moment_arm.
  EXPECT_NE(LoadError(dir, SdmHandYaml(joints)).find("'joints.f1_proximal.moment_arm': missing required key"),
            std::string::npos);
}

TEST(TendonsTest, SceneTendonForceBesideTendons) {
  test::TempDir dir;
  dir.Write("hand.yaml", SdmHandYaml(std::string(kJoints) + R"(tendons:
  - {name: a, max_force: 12, moment_arms: {f1_proximal: 0.010, f2_proximal: 0.010}}
  - {name: b, max_force: 25, moment_arms: {f3_proximal: 0.010, f4_proximal: 0.010}}
)"));
  const std::string object = "object: {mesh: " + test::SourcePath("scenes/objects/mug.obj") + ", mass: 0.2}\n";
  // Without quasistatic.tendon_force: the ramp ends at the largest maximum, 25 N.
  const SceneFile scene = LoadSceneFile(dir.Write("ok.yaml", "name: t\nhand: hand.yaml\n" + object));
  EXPECT_DOUBLE_EQ(scene.options.quasistatic.tendon_force, 25.0);
  const Actuation a = SceneActuation(scene.scene, scene.options);
  EXPECT_DOUBLE_EQ(a.max_forces[0], 12.0);
  EXPECT_DOUBLE_EQ(a.max_forces[1], 25.0);
  // With it: refused, naming the scene file and the key.
  const std::string bad = dir.Write("bad.yaml", "name: t\nhand: hand.yaml\n" + object + "quasistatic: {tendon_force: 20}\n");
  try {
    LoadSceneFile(bad);
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_NE(std::string(e.what()).find("'quasistatic.tendon_force': is set by the hand's tendons"), std::string::npos)
        << e.what();
  }
}

TEST(TendonsTest, OneTendonFormIsOneColumn) {
  // The shipped hand: one tendon of max force = the scene's tendon_force, arms = the joints' own.
  const Hand hand = LoadHand(test::SourcePath("scenes/hands/sdm.yaml"));
  EXPECT_TRUE(hand.tendons.empty());
  const Actuation a = HandActuation(hand, 33.0);
  ASSERT_EQ(a.NumTendons(), 1);
  EXPECT_DOUBLE_EQ(a.max_forces[0], 33.0);
  EXPECT_DOUBLE_EQ(a.moment_arms(hand.JointIndex("f1_proximal"), 0), 0.010);
  EXPECT_NEAR(a.moment_arms(hand.JointIndex("f1_distal"), 0), 0.006, 1e-15);
  // tau = r alpha - k (q - theta0) at alpha 20 N and q = theta0: 0.2 N m and 0.12 N m.
  const VecX tau = ActuationTorque(a, 20.0, a.rest);
  EXPECT_NEAR(tau[hand.JointIndex("f1_proximal")], 0.2, 1e-15);
  EXPECT_NEAR(tau[hand.JointIndex("f1_distal")], 0.12, 1e-15);
}

}  // namespace
}  // namespace graspsim
