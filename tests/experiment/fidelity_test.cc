// The model variants of the fidelity report (experiment/fidelity.h): the table's names and what
// each variant's scene resolves to, the overrides the table may not hold, and which misses are
// collected.
#include <gtest/gtest.h>

#include <stdexcept>

#include "quasistatic/qs_model.h"
#include "experiment/fidelity.h"

namespace graspsim {
namespace {

TEST(FidelityTest, TheVariantsAndWhatTheirScenesResolveTo) {
  std::vector<std::string> names;
  for (const ModelVariant& v : ModelVariants()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"paper", "review", "+pose", "+weight", "+weight balanced", "robust",
                                             "review+patches", "robust+patches"}));
  Scene scene;  // the defaults: the paper model
  scene.quasistatic.tendon_force = 30.0;
  const Scene paper = VariantScene(scene, ModelVariants()[0]);
  const Scene review = VariantScene(scene, ModelVariants()[1]);
  const Scene pose = VariantScene(scene, ModelVariants()[2]);
  const Scene weight = VariantScene(scene, ModelVariants()[3]);
  const Scene weight_balanced = VariantScene(scene, ModelVariants()[4]);
  const Scene robust = VariantScene(scene, ModelVariants()[5]);
  const Scene review_patches = VariantScene(scene, ModelVariants()[6]);
  const Scene robust_patches = VariantScene(scene, ModelVariants()[7]);
  EXPECT_TRUE(ResolveModel(weight_balanced.quasistatic).weight_hold);
  EXPECT_TRUE(ResolveModel(weight_balanced.quasistatic).weight_where_balanced);
  EXPECT_FALSE(ResolveModel(weight.quasistatic).weight_where_balanced);
  EXPECT_EQ(ResolveModel(weight_balanced.quasistatic).pose_samples, 0);
  EXPECT_FALSE(ResolveModel(review.quasistatic).patches);
  EXPECT_FALSE(ResolveModel(robust.quasistatic).patches);
  EXPECT_TRUE(ResolveModel(review_patches.quasistatic).patches);
  EXPECT_TRUE(ResolveModel(review_patches.quasistatic).rank_by_force);
  EXPECT_EQ(ResolveModel(review_patches.quasistatic).pose_samples, 0);
  EXPECT_TRUE(ResolveModel(robust_patches.quasistatic).patches);
  EXPECT_EQ(ResolveModel(robust_patches.quasistatic).pose_samples, 16);
  EXPECT_TRUE(UsesRobustRanking(robust_patches));
  EXPECT_TRUE(ResolveModel(weight.quasistatic).weight_hold);  // review + the weight stage
  EXPECT_TRUE(ResolveModel(weight.quasistatic).rank_by_force);
  EXPECT_FALSE(ResolveModel(review.quasistatic).weight_hold);
  EXPECT_FALSE(ResolveModel(robust.quasistatic).weight_hold);
  EXPECT_EQ(ResolveModel(paper.quasistatic).pose_samples, 0);
  EXPECT_FALSE(UsesRobustRanking(paper));
  EXPECT_TRUE(ResolveModel(review.quasistatic).rank_by_force);
  EXPECT_EQ(ResolveModel(review.quasistatic).pose_samples, 0);
  EXPECT_EQ(ResolveModel(pose.quasistatic).pose_samples, 16);
  EXPECT_FALSE(UsesRobustRanking(pose));  // +pose ranks as the review model
  EXPECT_EQ(ResolveModel(robust.quasistatic).pose_samples, 16);
  EXPECT_TRUE(UsesRobustRanking(robust));
  // Everything not overridden is the scene's.
  EXPECT_EQ(robust.quasistatic.tendon_force, 30.0);
}

TEST(FidelityTest, OnlyQuasistaticKeysAndTheRankingMayBeOverridden) {
  const Scene scene;
  EXPECT_EQ(VariantScene(scene, {"r", {{"ranking", "robust"}}}).planner.ranking, "robust");
  EXPECT_EQ(VariantScene(scene, {"w", {{"threshold_weight_fraction", "0.5"}}}).quasistatic.threshold_weight_fraction,
            0.5);
  EXPECT_THROW(VariantScene(scene, {"x", {{"friction", "0.5"}}}), std::logic_error);  // not quasistatic
  EXPECT_THROW(VariantScene(scene, {"x", {{"contact_tolerance", "0.001"}}}), std::logic_error);  // moves placements
  EXPECT_THROW(VariantScene(scene, {"x", {{"model", "mine"}}}), std::logic_error);
  EXPECT_THROW(VariantScene(scene, {"x", {{"pose_samples", "-2"}}}), std::logic_error);
  EXPECT_THROW(VariantScene(scene, {"x", {{"pose_error_mm", "many"}}}), std::logic_error);
  EXPECT_THROW(VariantScene(scene, {"x", {{"pose_samples", "1.5"}}}), std::logic_error);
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
