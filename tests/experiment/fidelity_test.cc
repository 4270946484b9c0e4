// The model variants of the fidelity report (experiment/fidelity.h): the table's names and what
// each variant's options resolve to, the overrides the table may not hold, which misses are
// collected, and the scores under each ground truth (experiment/ground_truth.h) with the
// firmness curve, on hand-made records.
#include <gtest/gtest.h>

#include <stdexcept>

#include "quasistatic/qs_model.h"
#include "experiment/fidelity.h"
#include "experiment/ground_truth.h"
#include "tests/experiment/both_engine_records.h"

namespace graspsim {
namespace {

TEST(FidelityTest, TheVariantsAndWhatTheirOptionsResolveTo) {
  std::vector<std::string> names;
  for (const ModelVariant& v : ModelVariants()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"paper", "review", "+pose", "+weight", "+weight balanced", "robust",
                                             "review+patches", "robust+patches", "quasidynamic"}));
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
  const RunOptions quasidynamic = VariantOptions(options, ModelVariants()[8]);
  EXPECT_TRUE(quasidynamic.quasistatic.Resolve().quasidynamic);
  EXPECT_FALSE(quasidynamic.quasistatic.Resolve().patches);
  EXPECT_EQ(quasidynamic.quasistatic.Resolve().pose_samples, 0);
  EXPECT_FALSE(paper.quasistatic.Resolve().quasidynamic);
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

// The six records of both_engine_records.h, worked by hand in the tests below.
using BothEngines = test::BothEngineRecords;
using test::EngineResult;

void ExpectMatrix(const ConfusionMatrix& c, int tp, int fp, int fn, int tn, const std::string& what) {
  EXPECT_EQ(c.stable_held, tp) << what;
  EXPECT_EQ(c.stable_dropped, fp) << what;
  EXPECT_EQ(c.unstable_held, fn) << what;
  EXPECT_EQ(c.unstable_dropped, tn) << what;
}

TEST(GroundTruthTest, TheConsensusLeavesTheUncertainOutAndEachEngineCountsThem) {
  const BothEngines b;
  EXPECT_EQ(LeadTruth(b.records[0]), Truth::kHeld);
  EXPECT_EQ(LeadTruth(b.records[1]), Truth::kUncertain);
  EXPECT_EQ(LeadTruth(b.records[2]), Truth::kNotHeld);
  EXPECT_EQ(EngineTruth(b.records[1], 0), Truth::kHeld);
  EXPECT_EQ(EngineTruth(b.records[1], 1), Truth::kNotHeld);
  EXPECT_EQ(UncertainIds(b.records), (std::vector<int>{101, 104}));
  // The variant ranks records 0 and 1 (its top two): one held, one uncertain.
  const VariantScore s = ScoreVariant("v", b.pointers, b.records, {0, 1}, DynamicsOptions());
  EXPECT_EQ(s.engine, "both");
  EXPECT_TRUE(s.both_engines);
  EXPECT_EQ(s.stable, 3);
  EXPECT_EQ(s.uncertain, 2);
  // The consensus over records 0, 2, 3, 5: TP 0, FP 2, FN 3, TN 5.
  ExpectMatrix(s.confusion, 1, 1, 1, 1, "consensus");
  EXPECT_DOUBLE_EQ(s.confusion.Precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.confusion.Recall(), 0.5);
  EXPECT_DOUBLE_EQ(s.Accuracy(), 0.5);
  // Bullet holds 0, 1, 3: TP 0 1, FP 2, FN 3, TN 4 5.
  ExpectMatrix(s.per_engine[0], 2, 1, 1, 2, "Bullet");
  // MuJoCo holds 0, 3, 4: TP 0, FP 1 2, FN 3 4, TN 5.
  ExpectMatrix(s.per_engine[1], 1, 2, 2, 1, "MuJoCo");
  EXPECT_EQ(s.top, 2);
  EXPECT_EQ(s.top_held, 1);
  EXPECT_EQ(s.top_uncertain, 1);
  // The misses leave the uncertain out: stable and dropped is record 2 only, held and unstable 3 only.
  VariantScore m;
  CollectVerdictMisses(b.pointers, b.records, {1, 2, 0}, &m);
  ASSERT_EQ(m.stable_dropped.size(), 1u);
  EXPECT_EQ(m.stable_dropped[0].record, 2);
  ASSERT_EQ(m.unstable_held.size(), 1u);
  EXPECT_EQ(m.unstable_held[0].record, 3);
}

TEST(GroundTruthTest, FirmnessIsTheLargerFractionOfTheHeldLimits) {
  const DynamicsOptions o;  // 2 cm, 20 deg
  EXPECT_DOUBLE_EQ(Firmness(EngineResult("bullet", true, 0.01, 5.0), o), 0.5);    // the displacement's
  EXPECT_DOUBLE_EQ(Firmness(EngineResult("bullet", true, 0.002, 15.0), o), 0.75); // the rotation's
  DynamicsOptions strict = o;
  strict.held_displacement = 0.01;
  EXPECT_DOUBLE_EQ(Firmness(EngineResult("bullet", true, 0.002, 1.0), strict), 0.2);  // read from the options
  const BothEngines b;
  EXPECT_DOUBLE_EQ(Firmness(b.records[0].dyn, o), 0.8);  // MuJoCo's 16 mm, though Bullet's is 0.1
  EXPECT_DOUBLE_EQ(Firmness(b.records[3].dyn, o), 0.15); // MuJoCo's 3 deg
}

TEST(GroundTruthTest, TheFirmnessCurveDropsTheMarginalHold) {
  const BothEngines b;
  const VariantScore s = ScoreVariant("v", b.pointers, b.records, {}, DynamicsOptions());
  ASSERT_EQ(FirmnessThresholds(), (std::vector<double>{1.0, 0.5, 0.25, 0.1, 0.05}));
  ASSERT_EQ(s.firmness.size(), 5u);
  // Threshold 1: the consensus as it is.
  ExpectMatrix(s.firmness[0], 1, 1, 1, 1, "firmness < 1");
  // Record 0 (0.8) no longer counts as held from 0.5 on: a false positive; record 3 (0.15) stays held.
  ExpectMatrix(s.firmness[1], 0, 2, 1, 1, "firmness < 0.5");
  ExpectMatrix(s.firmness[2], 0, 2, 1, 1, "firmness < 0.25");
  // From 0.1 on record 3 is not held either: a true negative.
  ExpectMatrix(s.firmness[3], 0, 2, 0, 2, "firmness < 0.1");
  ExpectMatrix(s.firmness[4], 0, 2, 0, 2, "firmness < 0.05");
}

TEST(GroundTruthTest, OneEngineIsItsOwnGroundTruth) {
  // The same six records on Bullet alone: its verdicts are the ground truth, nothing is uncertain.
  BothEngines b;
  for (CandidateRecord& r : b.records) {
    const DynamicResult bullet = r.dyn.engines[0];
    r.dyn = bullet;
  }
  const VariantScore s = ScoreVariant("v", b.pointers, b.records, {0, 1}, DynamicsOptions());
  EXPECT_EQ(s.engine, "bullet");
  EXPECT_FALSE(s.both_engines);
  EXPECT_EQ(s.uncertain, 0);
  ExpectMatrix(s.confusion, 2, 1, 1, 2, "Bullet alone");
  ExpectMatrix(s.per_engine[0], 0, 0, 0, 0, "no per-engine matrix");
  EXPECT_EQ(s.top_held, 2);
  EXPECT_EQ(s.top_uncertain, 0);
  // Bullet's own firmness: record 0 0.1 (2 deg), records 1 and 3 0.05 (1 deg; 1 mm): all below
  // 0.25, record 0 not below 0.1, none below 0.05.
  ExpectMatrix(s.firmness[2], 2, 1, 1, 2, "firmness < 0.25");
  ExpectMatrix(s.firmness[3], 1, 2, 1, 2, "firmness < 0.1");
  ExpectMatrix(s.firmness[4], 0, 3, 0, 3, "firmness < 0.05");
}

}  // namespace
}  // namespace graspsim
