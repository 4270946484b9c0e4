// The order of the stable grasps (tools/lib/ranking.h), on made-up results whose order is known.
#include <gtest/gtest.h>

#include <vector>

#include "tools/lib/ranking.h"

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

}  // namespace
}  // namespace graspsim
