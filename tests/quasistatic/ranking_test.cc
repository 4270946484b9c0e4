// The order of the stable grasps (quasistatic/ranking.h), on made-up results whose order is known.
#include <gtest/gtest.h>

#include <vector>

#include "quasistatic/ranking.h"

namespace graspsim {
namespace {

QsResult Result(double force, double epsilon, double accuracy = 1e-5) {
  QsResult r;
  r.outcome = QsOutcome::kStable;
  r.final_unbalanced_force = force;
  r.final_unbalanced = force;
  r.quality = force;
  r.epsilon = epsilon;
  r.final_accuracy = accuracy;
  return r;
}

std::vector<int> Ranked(const std::vector<QsResult>& results, bool by_force) {
  std::vector<const QsResult*> pointers;
  std::vector<int> order;
  for (size_t i = 0; i < results.size(); ++i) {
    pointers.push_back(&results[i]);
    order.push_back(static_cast<int>(i));
  }
  RankStable(pointers, by_force, &order);
  return order;
}

TEST(RankingTest, ForcesWithinTheQpsAccuracyAreTiedAndGoToTheLargerEpsilon) {
  // The QP's accuracy 1e-5 N (1e-5 F with F = 1 N): 3e-11, 2e-9 and 8e-6 N are one group,
  // ordered by epsilon; 3e-5 N is beyond 1e-5 of the group's smallest force.
  const std::vector<QsResult> results = {Result(3e-11, 0.10), Result(2e-9, 0.30), Result(8e-6, 0.20),
                                         Result(3e-5, 0.90)};
  EXPECT_EQ(Ranked(results, true), (std::vector<int>{1, 2, 0, 3}));
  // The paper's key ties only within 1e-9: the two smallest forces are apart.
  EXPECT_EQ(Ranked(results, false), (std::vector<int>{0, 1, 2, 3}));
}

TEST(RankingTest, TheUnbalancedForceComesBeforeTheTorque) {
  // |o| = 2.2 N from torque alone against |o_f| = 0.5 N: by force the torque-only one is first.
  QsResult torque_only = Result(0.0, 0.1);
  torque_only.final_unbalanced = torque_only.quality = 2.2;
  const std::vector<QsResult> results = {Result(0.5, 0.1), torque_only};
  EXPECT_EQ(Ranked(results, true), (std::vector<int>{1, 0}));
  EXPECT_EQ(Ranked(results, false), (std::vector<int>{0, 1}));
}

TEST(RankingTest, AGroupIsMeasuredFromItsSmallestForceSoTiesDoNotChain) {
  // 0, 0.8e-5, 1.6e-5, 2.4e-5 N with accuracy 1e-5: the first two tie, the next two tie; the
  // chain 0 ~ 0.8e-5 ~ 1.6e-5 does not make 0 and 1.6e-5 tied.
  const std::vector<QsResult> results = {Result(0.0, 0.1), Result(0.8e-5, 0.2), Result(1.6e-5, 0.3),
                                         Result(2.4e-5, 0.4)};
  EXPECT_EQ(Ranked(results, true), (std::vector<int>{1, 0, 3, 2}));
}

std::vector<int> RankedRobust(const std::vector<QsResult>& results, bool by_force) {
  std::vector<const QsResult*> pointers;
  std::vector<int> order;
  for (size_t i = 0; i < results.size(); ++i) {
    pointers.push_back(&results[i]);
    order.push_back(static_cast<int>(i));
  }
  RankStableRobust(pointers, by_force, &order);
  return order;
}

QsResult Robust(double force, double epsilon, double margin, double robustness) {
  QsResult r = Result(force, epsilon);
  r.weight_margin = margin;
  r.robustness = robustness;
  return r;
}

TEST(RankingTest, RobustOrdersByMarginThenRobustnessThenEpsilon) {
  // Margins 3, 2, 2, 2 (times the weight): 0 first whatever its force; among the margins of 2,
  // robustness 1 (3), then 0.5 twice (1, 2), the tie going to the larger epsilon (2: 0.3 > 0.1).
  const std::vector<QsResult> results = {Robust(0.9, 0.1, 3.0, 0.0), Robust(0.1, 0.1, 2.0, 0.5),
                                         Robust(0.2, 0.3, 2.0, 0.5), Robust(0.3, 0.1, 2.0, 1.0)};
  EXPECT_EQ(RankedRobust(results, true), (std::vector<int>{0, 3, 2, 1}));
  EXPECT_EQ(RankedRobust(results, false), (std::vector<int>{0, 3, 2, 1}));
}

TEST(RankingTest, RobustKeysNotComputedDropOutAndTodaysKeysDecide) {
  // Every margin negative (-1 and -5 are both "not computed"): robustness decides (2 has 1,
  // 0 and 1 have 0.25).
  std::vector<QsResult> results = {Robust(0.5, 0.2, -1.0, 0.25), Robust(0.1, 0.2, -5.0, 0.25),
                                   Robust(0.3, 0.1, -1.0, 1.0)};
  EXPECT_EQ(RankedRobust(results, true), (std::vector<int>{2, 1, 0}));
  // No robustness either (negative): epsilon decides (0 and 1 tie at 0.2 and keep the force
  // order, 1 before 0), then 2 with 0.1.
  for (QsResult& r : results) r.robustness = -1.0;
  EXPECT_EQ(RankedRobust(results, true), (std::vector<int>{1, 0, 2}));
  // Equal margin, robustness and epsilon: today's order exactly.
  const std::vector<QsResult> ties = {Result(3e-11, 0.10), Result(2e-9, 0.10), Result(8e-6, 0.10),
                                      Result(3e-5, 0.10)};
  EXPECT_EQ(RankedRobust(ties, true), Ranked(ties, true));
  EXPECT_EQ(RankedRobust(ties, false), Ranked(ties, false));
}

TEST(RankingTest, TheSceneChoosesTheRankingAndKeepsItsTop) {
  // Stable 0 (force 0.1, robustness 0.5), unstable 1, stable 2 (force 0.4, robustness 1), stable
  // 3 (force 0.2, robustness 0.75); top 2. Paper and review: by force, 0 then 3; robust: by
  // robustness, 2 then 3.
  std::vector<QsResult> results = {Robust(0.1, 0.2, -1.0, 0.5), Robust(0.0, 0.9, -1.0, 1.0),
                                   Robust(0.4, 0.2, -1.0, 1.0), Robust(0.2, 0.2, -1.0, 0.75)};
  results[1].outcome = QsOutcome::kSlip;
  std::vector<const QsResult*> pointers;
  for (const QsResult& r : results) pointers.push_back(&r);
  SceneFile scene;
  scene.options.planner.top = 2;
  EXPECT_EQ(TopStable(scene.options.quasistatic, scene.options.planner, pointers), (std::vector<int>{0, 3}));
  scene.options.quasistatic.model = AnalysisModel::kReview;
  EXPECT_EQ(TopStable(scene.options.quasistatic, scene.options.planner, pointers), (std::vector<int>{0, 3}));
  scene.options.quasistatic.model = AnalysisModel::kRobust;
  EXPECT_EQ(TopStable(scene.options.quasistatic, scene.options.planner, pointers), (std::vector<int>{2, 3}));
  scene.options.planner.ranking = PlannerRanking::kPaper;  // the model's keys under the robust model
  EXPECT_EQ(TopStable(scene.options.quasistatic, scene.options.planner, pointers), (std::vector<int>{0, 3}));
  scene.options.quasistatic.model = AnalysisModel::kPaper;
  scene.options.planner.ranking = PlannerRanking::kRobust;
  EXPECT_EQ(TopStable(scene.options.quasistatic, scene.options.planner, pointers), (std::vector<int>{2, 3}));
}

// The quasi-dynamic model's stable grasps are firm holds: by epsilon, then the smaller hold motion
// (quality), then the index; TopStable uses that order under the model.
TEST(RankingTest, QuasidynamicRanksByEpsilonThenHoldMotion) {
  std::vector<QsResult> results = {Result(0.20, 0.10), Result(0.00, 0.30), Result(0.10, 0.30), Result(0.05, 0.30),
                                   Result(0.00, 0.05)};
  results[4].outcome = QsOutcome::kDropsWeight;
  std::vector<const QsResult*> pointers;
  for (const QsResult& r : results) pointers.push_back(&r);
  std::vector<int> order = {0, 1, 2, 3};
  RankQuasidynamic(pointers, &order);
  EXPECT_EQ(order, (std::vector<int>{1, 3, 2, 0}));
  QuasistaticOptions qs;
  qs.model = AnalysisModel::kQuasidynamic;
  PlannerOptions planner;
  planner.top = 3;
  EXPECT_EQ(TopStable(qs, planner, pointers), (std::vector<int>{1, 3, 2}));
  planner.ranking = PlannerRanking::kPaper;  // an explicit ranking: the quality (hold motion) first
  EXPECT_EQ(TopStable(qs, planner, pointers), (std::vector<int>{1, 3, 2}));
  planner.top = 4;
  EXPECT_EQ(TopStable(qs, planner, pointers), (std::vector<int>{1, 3, 2, 0}));
  EXPECT_TRUE(qs.Resolve().quasidynamic);
  EXPECT_FALSE(qs.Resolve().patches) << "one point per pair under the model unless told otherwise";
  qs.patches = Patches::kOn;
  EXPECT_TRUE(qs.Resolve().patches);
}

}  // namespace
}  // namespace graspsim
