// The review model's switches (docs/design.md section 14, "The review model"), each on a finger
// whose answer can be worked out by hand: the outcome order, palm contacts left out of the QP,
// blocking only on contacts that oppose the motion, and the closing threshold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "quasistatic/qs_model.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

using test::FingerScene;
using test::FingerSceneOfBoxes;

QsResult Close(const SceneFile& scene) {
  QsWorkspace ws(scene.scene);
  return Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
}

TEST(ReviewModelTest, TheModelSetsEverySwitchAndASwitchOverridesIt) {
  QuasistaticOptions p;
  QsSwitches m = p.Resolve();
  EXPECT_FALSE(m.rank_by_force);
  EXPECT_FALSE(m.links_before_final_qp);
  EXPECT_EQ(m.threshold, ClosingThresholdRule::kFixed);
  EXPECT_TRUE(m.palm_in_qp);
  EXPECT_FALSE(m.block_on_opposing);
  // The review model, and the robust model: the review's switches and 16 pose samples.
  for (const auto& [model, pose_samples] : {std::pair<std::string, int>{"review", 0}, {"robust", 16}}) {
    EXPECT_TRUE(StringToOption(model, &p.model));
    m = p.Resolve();
    EXPECT_TRUE(m.rank_by_force) << model;
    EXPECT_TRUE(m.links_before_final_qp) << model;
    EXPECT_EQ(m.threshold, ClosingThresholdRule::kOff) << model;  // as GraspIt!, chosen by measurement
    EXPECT_TRUE(m.palm_in_qp) << model;                           // the better physics stays
    EXPECT_FALSE(m.block_on_opposing) << model;
    EXPECT_FALSE(m.weight_hold) << model;
    EXPECT_EQ(m.pose_samples, pose_samples) << model;
  }
  p.model = AnalysisModel::kReview;
  p.outcome_order = OutcomeOrder::kFinalQpFirst;
  p.palm_contacts = PalmContacts::kIgnored;
  p.closing_threshold = ClosingThresholdRule::kWeight;
  p.blocking = Blocking::kOpposing;
  m = p.Resolve();
  EXPECT_FALSE(m.links_before_final_qp);
  EXPECT_FALSE(m.palm_in_qp);
  EXPECT_EQ(m.threshold, ClosingThresholdRule::kWeight);
  EXPECT_TRUE(m.block_on_opposing);
}

TEST(ReviewModelTest, TheClosingThresholdIsFixedOffOrAShareOfTheWeight) {
  SceneFile scene = FingerScene(false, Vec3(-0.15, -0.05, -0.05), Vec3(-0.05, 0.05, 0.2), 10.0);  // 0.2 kg
  scene.options.quasistatic.unbalanced_threshold = 1.0;
  scene.options.quasistatic.closing_threshold = ClosingThresholdRule::kFixed;
  EXPECT_DOUBLE_EQ(ClosingThreshold(scene.options.quasistatic, scene.options.quasistatic.Resolve(), scene.scene.object.mass), 1.0);
  scene.options.quasistatic.closing_threshold = ClosingThresholdRule::kOff;
  EXPECT_EQ(ClosingThreshold(scene.options.quasistatic, scene.options.quasistatic.Resolve(), scene.scene.object.mass), std::numeric_limits<double>::infinity());
  scene.options.quasistatic.closing_threshold = ClosingThresholdRule::kWeight;
  scene.options.quasistatic.threshold_weight_fraction = 0.5;
  EXPECT_NEAR(ClosingThreshold(scene.options.quasistatic, scene.options.quasistatic.Resolve(), scene.scene.object.mass), 0.5 * 0.2 * 9.81, 1e-12);
}

TEST(ReviewModelTest, AFingerAloneIsTooFewContactsNotFinalSlip) {
  // The two-joint finger's distal link alone on a nearly frictionless wall (mu 0.001). At the
  // contact the tendon and the springs balance (a feasible closing QP); at alpha = 8 N both joints
  // must be balanced by one contact force along the normal: two equations, one unknown, so the
  // final QP is infeasible. The paper model solves it first (final_slip); the review model sees
  // one link touching first (too_few_contacts).
  SceneFile scene = FingerScene(true, Vec3(-0.2, -0.05, -0.05), Vec3(-0.08, 0.05, 0.3), 8.0);
  scene.scene.contact.friction = 0.001;
  const QsResult paper = Close(scene);
  EXPECT_EQ(paper.outcome, QsOutcome::kFinalSlip) << paper.message;
  EXPECT_EQ(paper.num_links, 1);
  scene.options.quasistatic.model = AnalysisModel::kReview;
  const QsResult review = Close(scene);
  EXPECT_EQ(review.outcome, QsOutcome::kTooFewContacts) << review.message;
  EXPECT_EQ(review.num_links, 1);
  EXPECT_EQ(review.events.back().stage, QsStage::kClosing);  // no final QP was solved
}

TEST(ReviewModelTest, IgnoredPalmContactsLeaveTheFingersForceUnbalanced) {
  // The one-joint finger presses a wall (x <= -0.05) toward -x; a second part of the object
  // touches the palm's +x face (0.05 mm gap), so the palm can push back along +x. Nearly
  // frictionless (mu 0.001), the finger's force is f = tau / z_c along -x (z_c the contact's
  // height over the joint axis, tau = r alpha - k theta). In the QP the palm balances it
  // (|o_f| << f); left out of the QP the finger's force is the whole unbalanced force. The palm
  // still counts as a touching link.
  SceneFile scene = FingerSceneOfBoxes(false,
                                   {{Vec3(-0.15, -0.05, -0.05), Vec3(-0.05, 0.05, 0.2)},
                                    {Vec3(0.11005, -0.05, -0.06), Vec3(0.2, 0.05, 0.0)}},
                                   10.0);
  scene.scene.contact.friction = 0.001;
  const QsResult in_qp = Close(scene);
  scene.options.quasistatic.palm_contacts = PalmContacts::kIgnored;
  const QsResult ignored = Close(scene);
  ASSERT_EQ(ignored.num_links, 2) << ignored.message;
  const QsContact* finger = nullptr;
  for (const QsContact& c : ignored.contacts)
    if (c.link_name == "proximal") finger = &c;
  ASSERT_NE(finger, nullptr);
  const double tau = 0.010 * 10.0 - 0.1 * ignored.final_q[0];
  const double f = tau / finger->point.z();
  EXPECT_NEAR(ignored.final_unbalanced_force, f, 0.01 * f);
  EXPECT_LT(in_qp.final_unbalanced_force, 0.5 * f);
}

TEST(ReviewModelTest, ALinkTouchedOnItsBackKeepsClosingWhenOnlyOpposingContactsBlock) {
  // A block 0.05 mm behind the proximal link's back (+x face at x = 0.005): the finger flexes
  // toward -x, away from it. Any touch blocks: the finger never moves. Blocking on opposing
  // contacts: the back contact does not oppose the motion, the finger closes freely to
  // theta = r alpha / k = 0.01 * 10 / 0.1 = 1.0 rad.
  SceneFile scene = FingerScene(false, Vec3(0.00505, -0.05, 0.02), Vec3(0.05, 0.05, 0.08), 10.0);
  const QsResult any = Close(scene);
  EXPECT_NEAR(any.final_q[0], 0.0, 1e-12);
  scene.options.quasistatic.blocking = Blocking::kOpposing;
  const QsResult opposing = Close(scene);
  EXPECT_NEAR(opposing.final_q[0], 1.0, 1e-9) << opposing.message;
  EXPECT_TRUE(opposing.contacts.empty());
}

TEST(ReviewModelTest, AContactTheLinkMovesIntoStillBlocks) {
  // The distal tip meets a wall it moves into: with either rule both joints stop at the contact.
  SceneFile scene = FingerScene(true, Vec3(-0.2, -0.05, -0.05), Vec3(-0.08, 0.05, 0.3), 8.0);
  const QsResult any = Close(scene);
  scene.options.quasistatic.blocking = Blocking::kOpposing;
  const QsResult opposing = Close(scene);
  ASSERT_FALSE(opposing.events.empty());
  EXPECT_EQ(scene.scene.hand.links[opposing.events[0].new_links.at(0)].name, "distal");
  EXPECT_NEAR(opposing.final_q[0], any.final_q[0], 1e-12);
  EXPECT_NEAR(opposing.final_q[1], any.final_q[1], 1e-12);
}

}  // namespace
}  // namespace graspsim
