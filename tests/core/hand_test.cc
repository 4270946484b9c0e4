// Forward kinematics of the SDM hand against hand-worked values; point Jacobians against
// finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hand.h"
#include "core/hand_io.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

class SdmHandTest : public ::testing::Test {
 protected:
  void SetUp() override { hand_ = LoadHand(test::SourcePath("scenes/hands/sdm.yaml")); }
  VecX Posture(double proximal_deg, double distal_deg) const {
    VecX q(hand_.NumJoints());
    for (int j = 0; j < hand_.NumJoints(); ++j)
      q[j] = Deg2Rad(hand_.joints[j].name.find("proximal") != std::string::npos ? proximal_deg : distal_deg);
    return q;
  }
  Vec3 Tip(const std::vector<Pose>& poses, const std::string& finger) const {
    return poses[hand_.LinkIndex(finger + "_distal")] * Vec3(0, 0, 0.05);
  }
  Hand hand_;
};

TEST_F(SdmHandTest, StructureAndActuation) {
  ASSERT_EQ(hand_.NumJoints(), 8);
  ASSERT_EQ(hand_.NumLinks(), 9);
  ASSERT_EQ(hand_.fingers.size(), 4u);
  const Joint& prox = hand_.joints[hand_.JointIndex("f1_proximal")];
  const Joint& dist = hand_.joints[hand_.JointIndex("f1_distal")];
  EXPECT_DOUBLE_EQ(prox.moment_arm, 0.010);
  EXPECT_DOUBLE_EQ(prox.stiffness, 0.25);
  EXPECT_NEAR(dist.moment_arm, 0.006, 1e-12);   // torque ratio 0.6
  EXPECT_NEAR(dist.stiffness, 0.15, 1e-12);     // stiffness ratio 0.6
  EXPECT_NEAR(prox.rest, Deg2Rad(-35), 1e-12);
  EXPECT_NEAR(prox.lower, Deg2Rad(-40), 1e-5);
  EXPECT_NEAR(dist.upper, Deg2Rad(110), 1e-5);
  // Free closing: theta0 + r alpha / k = -35 deg + 0.04 rad/N * 10 N.
  const VecX q = hand_.FreePosture(10.0);
  EXPECT_NEAR(q[hand_.JointIndex("f1_proximal")], Deg2Rad(-35) + 0.4, 1e-12);
  EXPECT_NEAR(q[hand_.JointIndex("f1_distal")], Deg2Rad(45) + 0.4, 1e-12);
  // At 40 N the distal joint would reach 45 deg + 91.7 deg: clamped at its 110 deg limit.
  EXPECT_NEAR(hand_.FreePosture(40.0)[hand_.JointIndex("f1_distal")], Deg2Rad(110), 1e-5);
  // Blocking rule: a contact on the distal link blocks both joints of that finger only.
  const std::vector<int> blocked = hand_.JointsToRoot(hand_.LinkIndex("f2_distal"));
  ASSERT_EQ(blocked.size(), 2u);
  EXPECT_EQ(hand_.joints[blocked[0]].name, "f2_proximal");
  EXPECT_EQ(hand_.joints[blocked[1]].name, "f2_distal");
}

TEST_F(SdmHandTest, ForwardKinematicsAtFlexedPosture) {
  // Proximal 30 deg, distal 60 deg relative. For the +x row (axis -y), flexion by t maps the
  // link's z to (-sin t, 0, cos t). Distal origin = (0.04 - 0.07 sin 30, y, 0.07 cos 30);
  // the distal is at 90 deg absolute, so its tip is 0.05 further along -x.
  std::vector<Pose> poses;
  ForwardKinematics(hand_, Pose::Identity(), Posture(30, 60), &poses);
  const double z = 0.07 * std::cos(Deg2Rad(30));
  EXPECT_TRUE(poses[hand_.LinkIndex("f1_distal")].translation().isApprox(Vec3(0.005, 0.0381, z), 1e-9));
  EXPECT_TRUE(Tip(poses, "f1").isApprox(Vec3(-0.045, 0.0381, z), 1e-9));
  // The -x row mirrors it (axis +y).
  EXPECT_TRUE(Tip(poses, "f3").isApprox(Vec3(0.045, 0.0127, z), 1e-9));
  EXPECT_TRUE(Tip(poses, "f4").isApprox(Vec3(0.045, -0.0381, z), 1e-9));
}

TEST_F(SdmHandTest, ForwardKinematicsAtRestWithPalmPose) {
  // Rest: proximal -35, distal +45 relative (+10 absolute):
  // tip x = 0.04 + 0.07 sin 35 - 0.05 sin 10, z = 0.07 cos 35 + 0.05 cos 10.
  const double x = 0.04 + 0.07 * std::sin(Deg2Rad(35)) - 0.05 * std::sin(Deg2Rad(10));
  const double z = 0.07 * std::cos(Deg2Rad(35)) + 0.05 * std::cos(Deg2Rad(10));
  EXPECT_NEAR(x, 0.071468, 1e-6);
  EXPECT_NEAR(z, 0.106581, 1e-6);
  // Palm turned 90 deg about world z and lifted 0.2 m: hand x -> world y, hand y -> world -x.
  Pose palm = Pose::Identity();
  palm.linear() = Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix();
  palm.translation() = Vec3(0, 0, 0.2);
  std::vector<Pose> poses;
  ForwardKinematics(hand_, palm, hand_.RestPosture(), &poses);
  EXPECT_TRUE(Tip(poses, "f1").isApprox(Vec3(-0.0381, x, 0.2 + z), 1e-9));
  EXPECT_TRUE(Tip(poses, "f3").isApprox(Vec3(-0.0127, -x, 0.2 + z), 1e-9));
}

TEST_F(SdmHandTest, PointJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Pose palm = PoseFromXyzRpy(Vec3(0.1, -0.2, 0.3), Vec3(0.3, -0.5, 1.1));
  for (int trial = 0; trial < 5; ++trial) {
    VecX q(hand_.NumJoints());
    for (int j = 0; j < hand_.NumJoints(); ++j)
      q[j] = hand_.joints[j].lower + unit(rng) * (hand_.joints[j].upper - hand_.joints[j].lower);
    std::vector<Pose> poses;
    ForwardKinematics(hand_, palm, q, &poses);
    for (int link = 0; link < hand_.NumLinks(); ++link) {
      const Vec3 local(0.0075 * (2 * unit(rng) - 1), 0.0085 * (2 * unit(rng) - 1), 0.05 * unit(rng));
      const Mat3X jac = PointJacobian(hand_, poses, link, poses[link] * local);
      for (int j = 0; j < hand_.NumJoints(); ++j) {
        const double h = 1e-6;
        VecX qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        std::vector<Pose> pp, pm;
        ForwardKinematics(hand_, palm, qp, &pp);
        ForwardKinematics(hand_, palm, qm, &pm);
        const Vec3 fd = (pp[link] * local - pm[link] * local) / (2 * h);
        EXPECT_LT((jac.col(j) - fd).norm(), 1e-8) << "link " << hand_.links[link].name << " joint "
                                                   << hand_.joints[j].name << " trial " << trial;
      }
    }
  }
}

TEST_F(SdmHandTest, DesignRatiosChangeDistalJointsOnly) {
  Hand h = hand_;
  h.ApplyDesignRatios(0.2, 0.3);
  for (const Finger& f : h.fingers) {
    const Joint& root = h.joints[f.joints[0]];
    EXPECT_DOUBLE_EQ(root.moment_arm, 0.010);
    EXPECT_DOUBLE_EQ(root.stiffness, 0.25);
    EXPECT_NEAR(h.joints[f.joints[1]].moment_arm, 0.002, 1e-15);
    EXPECT_NEAR(h.joints[f.joints[1]].stiffness, 0.075, 1e-15);
  }
}

}  // namespace
}  // namespace graspsim
