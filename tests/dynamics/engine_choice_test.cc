// The engine choice of the dynamic check (docs/design.md section 7a): the MuJoCo world is the
// scene's model, runs are repeatable and independent across threads, and engine both combines
// the two verdicts.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "core/placement.h"
#include "core/scene_params.h"
#include "dynamics/dynamic_grasp.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using testing_dyn::MakeBoxScene;
using testing_dyn::MakeSdmHand;
using testing_dyn::MakeTwoBoxScene;
using testing_dyn::PalmPose;
using Verdict = DynamicResult::Verdict;

Pose SidePinchPose() { return PalmPose(Vec3::UnitX(), Vec3::UnitY(), Vec3(-0.030, 0, 0)); }

TEST(EngineChoiceTest, NamesParseAndRoundTrip) {
  for (DynamicsEngine e : {DynamicsEngine::kBullet, DynamicsEngine::kMujoco, DynamicsEngine::kBoth}) {
    DynamicsEngine back = DynamicsEngine::kBullet;
    EXPECT_TRUE(StringToOption(OptionToString(e), &back));
    EXPECT_EQ(back, e);
  }
  DynamicsEngine e = DynamicsEngine::kMujoco;
  EXPECT_FALSE(StringToOption("dart", &e));
  EXPECT_EQ(e, DynamicsEngine::kMujoco);
  EXPECT_EQ(SceneFile().options.dynamics.engine, DynamicsEngine::kBoth) << "the default judges by the consensus";
  EXPECT_STREQ(VerdictName(Verdict::kUncertain), "uncertain");
}

TEST(EngineChoiceTest, BothHoldOnlyWhenBothHold) {
  DynamicResult held, dropped, ejected;
  held.verdict = Verdict::kHeld;
  held.engine = "bullet";
  dropped.verdict = Verdict::kDropped;
  dropped.engine = "mujoco";
  dropped.wall_seconds = 0.25;
  ejected.verdict = Verdict::kEjected;
  held.wall_seconds = 0.5;
  DynamicResult mujoco_held = held;
  mujoco_held.engine = "mujoco";
  EXPECT_EQ(CombineEngines(held, mujoco_held).verdict, Verdict::kHeld);
  const DynamicResult u = CombineEngines(held, dropped);
  EXPECT_EQ(u.verdict, Verdict::kUncertain);
  EXPECT_EQ(u.engine, "both");
  ASSERT_EQ(u.engines.size(), 2u);
  EXPECT_EQ(u.engines[0].verdict, Verdict::kHeld);
  EXPECT_EQ(u.engines[1].verdict, Verdict::kDropped);
  EXPECT_DOUBLE_EQ(u.wall_seconds, 0.75);
  EXPECT_NE(u.message.find("mujoco dropped"), std::string::npos) << u.message;
  EXPECT_EQ(CombineEngines(dropped, held).verdict, Verdict::kUncertain);
  EXPECT_EQ(CombineEngines(ejected, dropped).verdict, Verdict::kEjected) << "not held either way: Bullet's";
  EXPECT_EQ(CombineEngines(dropped, dropped).verdict, Verdict::kDropped);
}

// MuJoCo's links sit where core's forward kinematics puts them; its object has core's mass and
// com and the principal frame the Bullet world uses.
TEST(EngineChoiceTest, MujocoWorldMatchesCoreModel) {
  Hand hand = MakeSdmHand();
  SceneFile scene = MakeTwoBoxScene(hand);
  scene.options.dynamics.engine = DynamicsEngine::kMujoco;
  GraspSimulator sim(scene.scene, scene.options);
  const Pose palm = PalmPose(Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.02, 0.01, 0.2));
  const VecX q = hand.FreePosture(15.0);
  const DynamicsWorldInfo info = sim.Inspect(palm, q);
  std::vector<Pose> expected;
  ForwardKinematics(hand, palm, q, &expected);
  ASSERT_EQ(info.link_poses.size(), expected.size());
  for (size_t l = 0; l < expected.size(); ++l)
    EXPECT_LT((info.link_poses[l].matrix() - expected[l].matrix()).cwiseAbs().maxCoeff(), 1e-9) << hand.links[l].name;
  EXPECT_LT((info.q - q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(info.object_mass, 0.3, 1e-12);
  EXPECT_LT((info.object_body_in_object.translation() - scene.scene.object.mass_properties.com).norm(), 1e-9);
  scene.options.dynamics.engine = DynamicsEngine::kBullet;
  GraspSimulator bullet(scene.scene, scene.options);
  const DynamicsWorldInfo bi = bullet.Inspect(palm, q);
  EXPECT_LT((info.object_body_in_object.matrix() - bi.object_body_in_object.matrix()).cwiseAbs().maxCoeff(), 1e-9)
      << "the same principal frame";
}

// Runs are repeatable (the model's data is reset) and simulators on different threads are
// independent (model loads are serialised; each simulator has its own model).
TEST(EngineChoiceTest, MujocoRunsRepeatableAndThreadsIndependent) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.engine = DynamicsEngine::kMujoco;
  scene.options.dynamics.close_time = 0.4;
  scene.options.dynamics.hold_time = 0.3;
  GraspSimulator sim(scene.scene, scene.options);
  const DynamicResult a = sim.Simulate(SidePinchPose());
  const DynamicResult b = sim.Simulate(SidePinchPose());
  EXPECT_EQ(a.engine, "mujoco");
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ((a.final_object_in_palm.matrix() - b.final_object_in_palm.matrix()).norm(), 0.0);
  EXPECT_EQ((a.final_q - b.final_q).norm(), 0.0);
  DynamicResult ta_r, tb_r;
  std::thread ta([&] { ta_r = SimulateGrasp(scene.scene, scene.options, SidePinchPose()); });
  std::thread tb([&] { tb_r = SimulateGrasp(scene.scene, scene.options, SidePinchPose()); });
  ta.join();
  tb.join();
  EXPECT_EQ((ta_r.final_object_in_palm.matrix() - a.final_object_in_palm.matrix()).norm(), 0.0);
  EXPECT_EQ((tb_r.final_object_in_palm.matrix() - a.final_object_in_palm.matrix()).norm(), 0.0);
}

// Engine both runs each engine on the same placement and keeps both results.
TEST(EngineChoiceTest, BothKeepsEachEnginesResult) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.close_time = 0.4;
  scene.options.dynamics.hold_time = 0.3;
  scene.options.dynamics.engine = DynamicsEngine::kBoth;
  GraspSimulator sim(scene.scene, scene.options);
  const DynamicResult r = sim.Simulate(SidePinchPose());
  ASSERT_EQ(r.engines.size(), 2u);
  EXPECT_EQ(r.engine, "both");
  EXPECT_EQ(r.engines[0].engine, "bullet");
  EXPECT_EQ(r.engines[1].engine, "mujoco");
  const DynamicResult alone = sim.SimulateWith(DynamicsEngine::kMujoco, PlacementAt(scene.scene, SidePinchPose()),
                                               SceneActuation(scene.scene, scene.options));
  EXPECT_EQ((alone.final_q - r.engines[1].final_q).norm(), 0.0);
  std::printf("side pinch, 0.4 s + 0.3 s: bullet %s (%s), mujoco %s (%s)\n", VerdictName(r.engines[0].verdict),
              r.engines[0].message.c_str(), VerdictName(r.engines[1].verdict), r.engines[1].message.c_str());
  EXPECT_EQ(r.engines[0].verdict, Verdict::kHeld);
  EXPECT_EQ(r.engines[1].verdict, Verdict::kHeld);
  EXPECT_EQ(r.verdict, Verdict::kHeld);
}

}  // namespace
}  // namespace graspsim
