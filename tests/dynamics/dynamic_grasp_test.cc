// Tests of the Bullet dynamic cross-check (docs/design.md section 7).
#include "dynamics/dynamic_grasp.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <thread>

#include "core/placement.h"
#include "core/candidates.h"
#include "core/collision.h"
#include "core/hand_io.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using testing_dyn::MakeBoxScene;
using testing_dyn::MakeSdmHand;
using testing_dyn::MakeTwoBoxScene;
using testing_dyn::PalmPose;
using testing_dyn::Sanitized;
using Verdict = DynamicResult::Verdict;

void Print(const char* what, const DynamicResult& r) {
  std::printf("[%s] %s: %s | disp %.2f mm rot %.2f deg slip %.3f mm/s close %.2f mm links %d "
              "pen %.3f mm steps %d (closing %d) %.3f s\n",
              what, VerdictName(r.verdict), r.message.c_str(), r.displacement * 1e3, r.rotation_deg,
              r.slip_speed * 1e3, r.close_displacement * 1e3, r.links_touching,
              r.max_penetration * 1e3, r.steps, r.close_steps, r.wall_seconds);
}

// A 60 mm, 200 g cube, the hand's joint axes vertical (hand +y = world +z), approaching the
// cube's -x face with the palm on it: the cube is squeezed between the finger rows and gravity
// pulls it along the fingers' width, so only friction holds it.
Pose SidePinchPose() {
  return PalmPose(/*approach=*/Vec3::UnitX(), /*closing=*/Vec3::UnitY(), Vec3(-0.030, 0, 0));
}

TEST(DynamicGraspTest, VerdictNames) {
  EXPECT_STREQ(VerdictName(Verdict::kHeld), "held");
  EXPECT_STREQ(VerdictName(Verdict::kDropped), "dropped");
  EXPECT_STREQ(VerdictName(Verdict::kEjected), "ejected");
  EXPECT_STREQ(VerdictName(Verdict::kSimError), "sim_error");
  EXPECT_STREQ(VerdictName(Verdict::kNoContact), "no_contact");
}

TEST(DynamicGraspTest, OptionsValidate) {
  DynamicsOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.held_displacement = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("held_displacement"), std::string::npos);
  const SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  RunOptions run;
  run.dynamics = options;
  EXPECT_THROW(GraspSimulator(scene.scene, run), std::invalid_argument);
  options = DynamicsOptions{};
  options.settle_margin = 1.5;  // the extrapolated motion could pass the held limit
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("settle_margin"), std::string::npos);
  options = DynamicsOptions{};
  options.settle_outside = 0.9;
  EXPECT_FALSE(options.IsValid(&error));
  options = DynamicsOptions{};
  options.dynamics_margin = 0.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_NE(error.find("margin"), std::string::npos);
  run.dynamics = options;
  EXPECT_THROW(GraspSimulator(scene.scene, run), std::invalid_argument);
  // A simulator takes only a geometry built for its own scene.
  const SceneFile other = scene;
  EXPECT_THROW(GraspSimulator(scene.scene, BuildSceneGeometry(other.scene), scene.options), std::invalid_argument);
}

// The in-code hand has the numbers of the hand file the scenes use.
TEST(DynamicGraspTest, TestHandMatchesSdmFile) {
  const Hand file = LoadHand(GRASPSIM_SOURCE_DIR "/scenes/hands/sdm.yaml");
  const Hand code = MakeSdmHand();
  ASSERT_EQ(file.NumJoints(), code.NumJoints());
  ASSERT_EQ(file.NumLinks(), code.NumLinks());
  std::vector<Pose> pf, pc;
  const VecX q = file.FreePosture(20.0);
  ForwardKinematics(file, Pose::Identity(), q, &pf);
  ForwardKinematics(code, Pose::Identity(), q, &pc);
  for (int l = 0; l < file.NumLinks(); ++l) {
    EXPECT_LT((pf[l].matrix() - pc[l].matrix()).norm(), 1e-9) << file.links[l].name;
    EXPECT_NEAR(file.links[l].mass, code.links[l].mass, 1e-12);
  }
  for (int j = 0; j < file.NumJoints(); ++j) {
    EXPECT_NEAR(file.joints[j].moment_arm, code.joints[j].moment_arm, 1e-12);
    EXPECT_NEAR(file.joints[j].stiffness, code.joints[j].stiffness, 1e-12);
    EXPECT_NEAR(file.joints[j].rest, code.joints[j].rest, 1e-9);
    EXPECT_NEAR(file.joints[j].lower, code.joints[j].lower, 1e-6);
    EXPECT_NEAR(file.joints[j].upper, code.joints[j].upper, 1e-6);
  }
}

// The object's mass, principal inertia and com in Bullet are core's mass properties; the hand's
// links sit where core's forward kinematics puts them.
TEST(DynamicGraspTest, WorldMatchesCoreModel) {
  Hand hand = MakeSdmHand();
  // An object whose frame is neither at its com nor along its principal axes: two boxes, turned.
  SceneFile scene = MakeTwoBoxScene(hand);
  const MassProperties& mp = scene.scene.object.mass_properties;

  GraspSimulator sim(scene.scene, scene.options);
  const Pose palm = PalmPose(Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.02, 0.01, 0.2));
  const VecX q = hand.FreePosture(15.0);
  const DynamicsWorldInfo info = sim.Inspect(palm, q);

  EXPECT_NEAR(info.object_mass, mp.mass, 1e-12);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
  Vec3 bullet = info.object_inertia;
  std::sort(bullet.data(), bullet.data() + 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(bullet[i], eig.eigenvalues()[i], 1e-12 * eig.eigenvalues()[2]);
  EXPECT_LT((info.object_body_in_object.translation() - mp.com).norm(), 1e-12);
  // The body frame diagonalizes core's tensor: R^T I R = diag(bullet inertia).
  const Mat3 r = info.object_body_in_object.linear();
  const Mat3 diag = r.transpose() * mp.inertia * r;
  EXPECT_LT((diag - Mat3(info.object_inertia.asDiagonal())).norm(), 1e-12 * mp.inertia.norm());
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);

  std::vector<Pose> expected;
  ForwardKinematics(hand, palm, q, &expected);
  ASSERT_EQ(info.link_poses.size(), expected.size());
  for (size_t l = 0; l < expected.size(); ++l) {
    EXPECT_LT((info.link_poses[l].matrix() - expected[l].matrix()).norm(), 1e-9) << hand.links[l].name;
    EXPECT_NEAR(info.link_masses[l], hand.links[l].mass, 1e-12);
  }
  for (int j = 0; j < hand.NumJoints(); ++j) EXPECT_NEAR(info.q[j], q[j], 1e-12);
}

// With nothing to touch, every joint settles at clamp(theta0 + r alpha / k): the posture
// Hand::FreePosture(alpha) predicts. The joint axes are vertical, so gravity gives no torque.
TEST(DynamicGraspTest, FreeClosingSettlesAtFreePosture) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  const Pose far = PalmPose(Vec3::UnitX(), Vec3::UnitY(), Vec3(-1.0, 0.0, 0.0));
  scene.options.dynamics.early_exit = false;
  const DynamicResult r = SimulateGrasp(scene.scene, scene.options, far);
  Print("free", r);
  EXPECT_EQ(r.links_touching, 0);
  EXPECT_NE(r.verdict, Verdict::kHeld);
  const VecX expected = scene.scene.hand.FreePosture(scene.options.quasistatic.tendon_force);
  ASSERT_EQ(r.final_q.size(), expected.size());
  for (int j = 0; j < expected.size(); ++j) {
    std::printf("  %s: %.4f deg (free posture %.4f)\n", scene.scene.hand.joints[j].name.c_str(),
                Rad2Deg(r.final_q[j]), Rad2Deg(expected[j]));
    EXPECT_NEAR(Rad2Deg(r.final_q[j]), Rad2Deg(expected[j]), 1.0) << scene.scene.hand.joints[j].name;
  }
}

TEST(DynamicGraspTest, PinchedCubeHeldWithFrictionDroppedWithout) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  const DynamicResult grip = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  Print("mu 1.0", grip);
  EXPECT_EQ(grip.verdict, Verdict::kHeld) << grip.message;
  EXPECT_GE(grip.links_touching, 2);
  EXPECT_LT(grip.max_penetration, 0.002);

  scene.scene.contact.friction = 0.05;
  const DynamicResult slip = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  Print("mu 0.05", slip);
  EXPECT_EQ(slip.verdict, Verdict::kDropped) << slip.message;
}

// The side pinch settles early in the hold: with dynamics.early_end the run stops after the
// 1000 closing steps and at least one 100-step window of the hold, instead of all 2500 steps,
// and the verdict is the full hold's.
TEST(DynamicGraspTest, SettledPinchEndsEarlyWithTheFullHoldsVerdict) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.early_end = false;
  const DynamicResult full = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  scene.options.dynamics.early_end = true;
  const DynamicResult early = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  Print("full hold", full);
  Print("early end", early);
  EXPECT_EQ(full.verdict, Verdict::kHeld) << full.message;
  EXPECT_EQ(early.verdict, Verdict::kHeld) << early.message;
  EXPECT_EQ(full.steps, 2500);
  EXPECT_GE(early.steps, 1100);
  EXPECT_LT(early.steps, 2500);
  EXPECT_NE(early.message.find("settled"), std::string::npos) << early.message;
  EXPECT_LT(early.displacement, 0.5 * 0.02);  // the end's extrapolation stays within 1 cm
}

// The closing's early end (docs/design.md section 7): with the ramp over the whole closing (the
// default) it never acts, so every run closes for 1000 steps; with the ramp over 0.5 s the
// pinch has settled (fingers stopped on the cube, the cube at rest in the virtual support) one
// 100-step window after the ramp at the soonest, so the closing takes 600 to 999 steps, and the
// cube is held either way.
TEST(DynamicGraspTest, SettledClosingEndsEarlyOnlyAfterAShorterRamp) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  ASSERT_TRUE(scene.options.dynamics.early_end_closing);
  const DynamicResult full_ramp = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  scene.options.dynamics.ramp_time = 0.5;
  const DynamicResult short_ramp = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  scene.options.dynamics.early_end_closing = false;
  const DynamicResult short_ramp_full_closing = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  Print("ramp 1 s", full_ramp);
  Print("ramp 0.5 s, early end", short_ramp);
  Print("ramp 0.5 s, whole closing", short_ramp_full_closing);
  EXPECT_EQ(full_ramp.close_steps, 1000);
  EXPECT_EQ(short_ramp_full_closing.close_steps, 1000);
  EXPECT_GE(short_ramp.close_steps, 600);
  EXPECT_LT(short_ramp.close_steps, 1000);
  for (const DynamicResult* r : {&full_ramp, &short_ramp, &short_ramp_full_closing})
    EXPECT_EQ(r->verdict, Verdict::kHeld) << r->message;
}

// Bullet's creep of a friction-held object is a solver-convergence effect: it shrinks as the
// solver iterates more (here from ~1 mm/s at 10 iterations to ~0.01 mm/s at 100).
TEST(DynamicGraspTest, CreepShrinksWithSolverIterations) {
  if (Sanitized()) GTEST_SKIP() << "the longest run (100 iterations); skipped under sanitizers";
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.solver_iterations = 10;
  const DynamicResult few = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  scene.options.dynamics.solver_iterations = 100;
  const DynamicResult many = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  Print("10 iterations", few);
  Print("100 iterations", many);
  ASSERT_EQ(few.verdict, Verdict::kHeld);
  ASSERT_EQ(many.verdict, Verdict::kHeld);
  EXPECT_LT(many.slip_speed, 0.5 * few.slip_speed);
  EXPECT_LT(many.slip_speed, 1e-3);  // m/s: 1.5 mm over the whole hold at most
}

// The fingers pass beside the cube: the palm alone cannot hold it.
TEST(DynamicGraspTest, MissedGraspNotHeld) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  // From above, the palm on the top face, shifted 77 mm along the fingers' width: the
  // fingers close beside the cube and only a 3 mm strip of the palm touches it.
  const Pose palm = PalmPose(Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.0, -0.077, 0.030));
  const DynamicResult r = SimulateGrasp(scene.scene, scene.options, palm);
  Print("miss", r);
  EXPECT_NE(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_NE(r.verdict, Verdict::kSimError) << r.message;
}

// One finger pushes the cube sideways with nothing to oppose it: the virtual support gives way
// at unbalanced_threshold, and holds it in place when its limit is large.
TEST(DynamicGraspTest, UnbalancedPushMovesObject) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.hold_time = 0.0;
  // From above, 10 mm over the top face, shifted so that only finger f1 overlaps the cube.
  const Pose palm = PalmPose(Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.0, -0.065, 0.040));
  scene.options.dynamics.early_exit = false;
  const DynamicResult weak = SimulateGrasp(scene.scene, scene.options, palm);
  Print("push 1 N", weak);
  scene.options.quasistatic.unbalanced_threshold = 50.0;
  const DynamicResult strong = SimulateGrasp(scene.scene, scene.options, palm);
  Print("push 50 N", strong);
  EXPECT_GT(weak.close_displacement, 0.01);
  EXPECT_LT(strong.close_displacement, 0.002);
}

// On a table the cube waits for the fingers under gravity, then is held when the table goes.
TEST(DynamicGraspTest, TableSupport) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.support = Support::kTable;
  scene.scene.object.pose.translation() = Vec3(0.3, -0.2, 0.5);
  // From above, the palm on the top face.
  const Pose palm = PalmPose(Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(0.0, 0.0, 0.030));
  const DynamicResult r = SimulateGrasp(scene.scene, scene.options, palm);
  Print("table", r);
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_LT(r.close_displacement, 0.002);
}

// SimulateCandidate places the hand with core's Place, exactly as the analyzer does.
TEST(DynamicGraspTest, CandidateUsesCorePlacement) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.close_time = 0.2;
  scene.options.dynamics.hold_time = 0.1;
  const std::vector<Candidate> candidates = GenerateCandidates(scene.scene, scene.options.planner);
  ASSERT_FALSE(candidates.empty());
  const Candidate& c = candidates[candidates.size() / 2];
  CollisionWorld collision(scene.scene);
  GraspSimulator sim(scene.scene, scene.options);
  const DynamicResult via_candidate = sim.SimulateCandidate(c, &collision);
  const Placement placement = Place(scene.scene, c, scene.options.quasistatic.contact_tolerance, &collision);
  ASSERT_TRUE(placement.contact);
  const DynamicResult direct = sim.Simulate(placement, SceneActuation(scene.scene, scene.options));
  EXPECT_EQ(via_candidate.verdict, direct.verdict);
  EXPECT_EQ((via_candidate.final_object_in_palm.matrix() - direct.final_object_in_palm.matrix()).norm(), 0.0);

  // Pointing away from the object: nothing is touched along the approach.
  Candidate away = c;
  away.start.linear().col(2) *= -1.0;
  away.start.linear().col(1) *= -1.0;
  const DynamicResult none = sim.SimulateCandidate(away, nullptr);
  EXPECT_EQ(none.verdict, Verdict::kNoContact) << none.message;
  EXPECT_EQ(none.steps, 0);
}

TEST(DynamicGraspTest, RepeatableRuns) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  if (Sanitized()) {
    scene.options.dynamics.close_time = 0.2;
    scene.options.dynamics.hold_time = 0.1;
  }
  GraspSimulator sim(scene.scene, scene.options);
  const DynamicResult a = sim.Simulate(SidePinchPose());
  const DynamicResult b = sim.Simulate(SidePinchPose());
  const DynamicResult c = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.verdict, c.verdict);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_LE((a.final_object_in_palm.matrix() - b.final_object_in_palm.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((a.final_object_in_palm.matrix() - c.final_object_in_palm.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((a.final_q - b.final_q).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace graspsim

namespace graspsim {
namespace {

// Simulators on different threads are independent: the same grasp gives the same answer.
TEST(DynamicGraspTest, ThreadsAreIndependent) {
  SceneFile scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0);
  scene.options.dynamics.close_time = 0.2;
  scene.options.dynamics.hold_time = 0.1;
  const DynamicResult alone = SimulateGrasp(scene.scene, scene.options, SidePinchPose());
  DynamicResult a, b;
  std::thread ta([&] { a = SimulateGrasp(scene.scene, scene.options, SidePinchPose()); });
  std::thread tb([&] { b = SimulateGrasp(scene.scene, scene.options, SidePinchPose()); });
  ta.join();
  tb.join();
  EXPECT_EQ((a.final_object_in_palm.matrix() - alone.final_object_in_palm.matrix()).norm(), 0.0);
  EXPECT_EQ((b.final_object_in_palm.matrix() - alone.final_object_in_palm.matrix()).norm(), 0.0);
  EXPECT_EQ((a.final_q - alone.final_q).norm(), 0.0);
}

}  // namespace
}  // namespace graspsim
