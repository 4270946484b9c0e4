// The model variants of the fidelity report (experiment/fidelity.h): the table's names and what
// each variant's options resolve to, the overrides the table may not hold, and which misses are
// collected.
#include <gtest/gtest.h>

#include <stdexcept>

#include "quasistatic/qs_model.h"
#include "experiment/fidelity.h"

namespace graspsim {
namespace {

TEST(FidelityTest, TheVariantsAndWhatTheirOptionsResolveTo) {
  std::vector<std::string> names;
  for (const ModelVariant& v : ModelVariants()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"paper", "review", "+pose", "+weight", "+weight balanced", "robust",
                                             "review+patches", "robust+patches"}));
  RunOptions options;  // the defaults: the paper model
  options.quasistatic.tendon_force = 30.0;
  const RunOptions paper = VariantOptions(options, ModelVariants()[0]);
  const RunOptions review = VariantOptions(options, ModelVariants()[1]);
  const RunOptions pose = VariantOptions(options, ModelVariants()[2]);
  const RunOptions weight = VariantOptions(options, ModelVariants()[3]);
  const RunOptions weight_balanced = VariantOptions(options, ModelVariants()[4]);
  const RunOptions robust = VariantOptions(options, ModelVariants()[5]);
  const RunOptions review_patches = VariantOptions(options, ModelVariants()[6]);
  const RunOptions robust_patches = VariantOptions(options, ModelVariants()[7]);
  EXPECT_TRUE(weight_balanced.quasistatic.Resolve().weight_hold);
  EXPECT_TRUE(weight_balanced.quasistatic.Resolve().weight_where_balanced);
  EXPECT_FALSE(weight.quasistatic.Resolve().weight_where_balanced);
  EXPECT_EQ(weight_balanced.quasistatic.Resolve().pose_samples, 0);
  EXPECT_FALSE(review.quasistatic.Resolve().patches);
  EXPECT_FALSE(robust.quasistatic.Resolve().patches);
  EXPECT_TRUE(review_patches.quasistatic.Resolve().patches);
  EXPECT_TRUE(review_patches.quasistatic.Resolve().rank_by_force);
  EXPECT_EQ(review_patches.quasistatic.Resolve().pose_samples, 0);
  EXPECT_TRUE(robust_patches.quasistatic.Resolve().patches);
  EXPECT_EQ(robust_patches.quasistatic.Resolve().pose_samples, 16);
  EXPECT_TRUE(robust_patches.planner.RobustRanking(robust_patches.quasistatic.model));
  EXPECT_TRUE(weight.quasistatic.Resolve().weight_hold);  // review + the weight stage
  EXPECT_TRUE(weight.quasistatic.Resolve().rank_by_force);
  EXPECT_FALSE(review.quasistatic.Resolve().weight_hold);
  EXPECT_FALSE(robust.quasistatic.Resolve().weight_hold);
  EXPECT_EQ(paper.quasistatic.Resolve().pose_samples, 0);
  EXPECT_FALSE(paper.planner.RobustRanking(paper.quasistatic.model));
  EXPECT_TRUE(review.quasistatic.Resolve().rank_by_force);
  EXPECT_EQ(review.quasistatic.Resolve().pose_samples, 0);
  EXPECT_EQ(pose.quasistatic.Resolve().pose_samples, 16);
  EXPECT_FALSE(pose.planner.RobustRanking(pose.quasistatic.model));  // +pose ranks as the review model
  EXPECT_EQ(robust.quasistatic.Resolve().pose_samples, 16);
  EXPECT_TRUE(robust.planner.RobustRanking(robust.quasistatic.model));
  // Everything not overridden is the scene's.
  EXPECT_EQ(robust.quasistatic.tendon_force, 30.0);
}

TEST(FidelityTest, OnlyQuasistaticKeysAndTheRankingMayBeOverridden) {
  const RunOptions options;
  EXPECT_EQ(VariantOptions(options, {"r", {{"ranking", "robust"}}}).planner.ranking, PlannerRanking::kRobust);
  EXPECT_EQ(VariantOptions(options, {"w", {{"threshold_weight_fraction", "0.5"}}}).quasistatic.threshold_weight_fraction,
            0.5);
  EXPECT_THROW(VariantOptions(options, {"x", {{"friction", "0.5"}}}), std::logic_error);  // not quasistatic
  EXPECT_THROW(VariantOptions(options, {"x", {{"contact_tolerance", "0.001"}}}), std::logic_error);  // moves placements
  EXPECT_THROW(VariantOptions(options, {"x", {{"model", "mine"}}}), std::logic_error);
  EXPECT_THROW(VariantOptions(options, {"x", {{"pose_samples", "-2"}}}), std::logic_error);
  EXPECT_THROW(VariantOptions(options, {"x", {{"pose_error_mm", "many"}}}), std::logic_error);
  EXPECT_THROW(VariantOptions(options, {"x", {{"pose_samples", "1.5"}}}), std::logic_error);
}

// Records 0-7 with hand-chosen verdicts: the misses are picked by hand from the table below.
TEST(FidelityTest, TheFirstMissesAreTakenInRankingOrderAndFromTheFirmestHold) {
  //  record:      0        1        2        3        4        5        6        7
  //  stable:      yes      yes      yes      yes      no       no       no       no
  //  dynamics:    dropped  held     dropped  dropped  held     held     held     not run
  //  com motion:  -        -        -        -        9 mm     1 mm     4 mm     -
  const bool stable[] = {true, true, true, true, false, false, false, false};
  const int verdict[] = {0, 1, 0, 0, 1, 1, 1, -1};  // 1 held, 0 dropped, -1 not run
  const double motion[] = {0.05, 0.0, 0.05, 0.05, 0.009, 0.001, 0.004, 0.0};
  std::vector<QsResult> results(8);
  std::vector<CandidateRecord> records(8);
  for (int i = 0; i < 8; ++i) {
    results[i].outcome = stable[i] ? QsOutcome::kStable : QsOutcome::kSlip;
    results[i].epsilon = 0.1 * i;  // tags the copy
    records[i].candidate.id = 100 + i;
    records[i].has_dynamics = verdict[i] >= 0;
    records[i].dyn.verdict = verdict[i] == 1 ? DynamicResult::Verdict::kHeld : DynamicResult::Verdict::kDropped;
    records[i].dyn.displacement = motion[i];
  }
  std::vector<const QsResult*> pointers;
  for (const QsResult& r : results) pointers.push_back(&r);
  VariantScore s;
  // The variant ranks its stable results 3, 1, 2, 0: its dropped ones in that order are 3, 2, 0.
  CollectVerdictMisses(pointers, records, {3, 1, 2, 0}, &s);
  ASSERT_EQ(s.stable_dropped.size(), 3u);
  EXPECT_EQ(s.stable_dropped[0].record, 3);
  EXPECT_EQ(s.stable_dropped[1].record, 2);
  EXPECT_EQ(s.stable_dropped[2].record, 0);
  EXPECT_DOUBLE_EQ(s.stable_dropped[0].qs.epsilon, 0.3);  // the variant's own result, copied
  // Held but not stable: 4 (9 mm), 5 (1 mm), 6 (4 mm), firmest first: 5, 6, 4.
  ASSERT_EQ(s.unstable_held.size(), 3u);
  EXPECT_EQ(s.unstable_held[0].record, 5);
  EXPECT_EQ(s.unstable_held[1].record, 6);
  EXPECT_EQ(s.unstable_held[2].record, 4);
  // At most kVerdictMisses (3) of each: a fourth dropped grasp ranked last is not taken.
  results[7].outcome = QsOutcome::kStable;
  records[7].has_dynamics = true;
  VariantScore t;
  CollectVerdictMisses(pointers, records, {3, 1, 2, 0, 7}, &t);
  EXPECT_EQ(t.stable_dropped.size(), 3u);
  EXPECT_EQ(t.stable_dropped.back().record, 0);
}

}  // namespace
}  // namespace graspsim
