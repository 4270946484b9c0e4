// The dynamic check of hands with several tendons (docs/design.md section 7), on both engines:
// free closing settles where each tendon's maximum puts its fingers (worked by hand), and four
// tendons at one maximum run exactly as the one-tendon hand of the same arms.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/actuation.h"
#include "core/placement.h"
#include "dynamics/dynamic_grasp.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using testing_dyn::MakeBoxScene;
using testing_dyn::MakeSdmHand;
using testing_dyn::PalmPose;

// `hand` with one tendon per finger: the finger's one-tendon arms, max force `max_force[finger]`.
Hand WithTendonPerFinger(Hand hand, const std::vector<double>& max_force) {
  hand.tendons.clear();
  hand.max_force = 0.0;
  for (size_t f = 0; f < hand.fingers.size(); ++f) {
    Tendon t{"t" + std::to_string(f + 1), max_force[f], VecX::Zero(hand.NumJoints())};
    for (int j : hand.fingers[f].joints) t.moment_arm[j] = hand.joints[j].moment_arm;
    hand.tendons.push_back(t);
    hand.max_force = std::max(hand.max_force, max_force[f]);
  }
  for (Joint& jt : hand.joints) jt.moment_arm = 0.0;
  return hand;
}

const DynamicsEngine kEngines[] = {DynamicsEngine::kBullet, DynamicsEngine::kMujoco};

TEST(TendonsDynamicsTest, FreeClosingSettlesAtEachTendonsMaximum) {
  // The +x row's fingers (f1, f2) at most 10 N, the -x row's (f3, f4) at most 20 N. Proximal
  // r/k = 0.010/0.25 = 0.04 rad/N, distal 0.006/0.15 = 0.04 rad/N, rest -35 / +45 deg:
  //   10 N: proximal -35 + 22.92 = -12.08 deg, distal 45 + 22.92 = 67.92 deg
  //   20 N: proximal -35 + 45.84 =  10.84 deg, distal 45 + 45.84 = 90.84 deg
  // all inside the limits. Nothing in reach; the joint axes are vertical, so gravity gives no torque.
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.scene.hand = WithTendonPerFinger(scene.scene.hand, {10.0, 10.0, 20.0, 20.0});
  scene.options.quasistatic.tendon_force = 20.0;
  const Actuation actuation = SceneActuation(scene.scene, scene.options);
  ASSERT_EQ(actuation.NumTendons(), 4);
  const Pose far = PalmPose(Vec3::UnitX(), Vec3::UnitY(), Vec3(-1.0, 0.0, 0.0));
  scene.options.dynamics.early_exit = false;
  GraspSimulator sim(scene.scene, scene.options);
  for (DynamicsEngine engine : kEngines) {
    const DynamicResult r = sim.SimulateWith(engine, PlacementAt(scene.scene, far), actuation);
    EXPECT_EQ(r.links_touching, 0) << r.engine;
    ASSERT_EQ(r.final_q.size(), 8);
    for (int f = 0; f < 4; ++f) {
      const double force = f < 2 ? 10.0 : 20.0;
      const int p = scene.scene.hand.fingers[f].joints[0], d = scene.scene.hand.fingers[f].joints[1];
      EXPECT_NEAR(Rad2Deg(r.final_q[p]), -35.0 + Rad2Deg(0.04 * force), 1.0) << r.engine << " finger " << f;
      EXPECT_NEAR(Rad2Deg(r.final_q[d]), 45.0 + Rad2Deg(0.04 * force), 1.0) << r.engine << " finger " << f;
    }
  }
}

TEST(TendonsDynamicsTest, FourTendonsAtOneForceRunAsTheOneTendonHand) {
  // The side pinch of a 60 mm cube (dynamic_grasp_test's): one tendon at 40 N, then one tendon
  // per finger at 40 N. The joint torques are the same numbers, so is every step of the run.
  const SceneFile one = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  SceneFile four = one;
  four.scene.hand = WithTendonPerFinger(one.scene.hand, {40.0, 40.0, 40.0, 40.0});
  const Pose pinch = PalmPose(Vec3::UnitX(), Vec3::UnitY(), Vec3(-0.030, 0, 0));
  GraspSimulator sim_one(one.scene, one.options), sim_four(four.scene, four.options);
  for (DynamicsEngine engine : kEngines) {
    const DynamicResult a = sim_one.SimulateWith(engine, PlacementAt(one.scene, pinch), SceneActuation(one.scene, one.options));
    const DynamicResult b = sim_four.SimulateWith(engine, PlacementAt(four.scene, pinch), SceneActuation(four.scene, four.options));
    EXPECT_EQ(a.verdict, DynamicResult::Verdict::kHeld) << a.engine << ": " << a.message;
    EXPECT_EQ(a.verdict, b.verdict) << a.engine;
    EXPECT_EQ(a.steps, b.steps) << a.engine;
    EXPECT_NEAR(a.displacement, b.displacement, 1e-12) << a.engine;
    EXPECT_NEAR(a.rotation_deg, b.rotation_deg, 1e-9) << a.engine;
    EXPECT_LE((a.final_q - b.final_q).lpNorm<Eigen::Infinity>(), 1e-12) << a.engine;
    EXPECT_EQ(a.links_touching, b.links_touching) << a.engine;
  }
}

}  // namespace
}  // namespace graspsim
