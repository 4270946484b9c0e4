// The fidelity report's pages (report/fidelity_report.h): the robust variant's misses listed, what
// the report says without variants, and its tables under each ground truth with the firmness
// curve, on hand-made records.
#include <gtest/gtest.h>

#include <string>

#include "experiment/fidelity.h"
#include "experiment/ground_truth.h"
#include "report/fidelity_report.h"
#include "tests/experiment/both_engine_records.h"

namespace graspsim {
namespace {

TEST(FidelityTest, TheReportListsTheRobustVariantsMisses) {
  SceneRun run;
  run.name = "box";
  run.records.resize(2);
  run.records[0].candidate.id = 41;
  run.records[0].candidate.face = "+z";
  run.records[0].has_dynamics = true;
  run.records[0].dyn.verdict = DynamicResult::Verdict::kDropped;
  run.records[0].dyn.displacement = 0.0502;
  run.records[0].dyn.rotation_deg = 137.7;
  run.records[1].candidate.id = 42;
  run.records[1].candidate.face = "-y";
  run.records[1].has_dynamics = true;
  run.records[1].dyn.verdict = DynamicResult::Verdict::kHeld;
  run.variants.resize(ModelVariants().size());
  for (size_t v = 0; v < ModelVariants().size(); ++v) run.variants[v].name = ModelVariants()[v].name;
  QsResult stable;
  stable.outcome = QsOutcome::kStable;
  stable.epsilon = 0.172;
  stable.final_unbalanced_force = 1.375;
  stable.robustness = 1.0;
  stable.num_links = 3;
  QsResult low = stable;
  low.outcome = QsOutcome::kLowEpsilon;
  low.epsilon = 0.009;
  low.robustness = -1.0;
  low.num_links = 2;
  VariantScore& robust = run.variants[5];
  ASSERT_EQ(robust.name, "robust");
  robust.stable_dropped.push_back({0, stable});
  robust.unstable_held.push_back({1, low});
  run.variants[1].stable_dropped.push_back({1, stable});  // the review variant's: not listed
  ASSERT_EQ(MissesScore(run), &run.variants[5]);
  const std::string md = FidelityMarkdown({&run});
  EXPECT_NE(md.find("## Where the robust variant misses"), std::string::npos) << md;
  EXPECT_NE(md.find("| box | stable, not held | 41 | +z | stable | 0.172 | 1.375 N | 1.00 | 3 | dropped | 50.2 mm, 137.7 deg |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| box | held, not stable | 42 | -y | low_epsilon | 0.009 | 1.375 N | - | 2 | held | 0.0 mm, 0.0 deg |"),
            std::string::npos) << md;
  EXPECT_EQ(md.find("| box | stable, not held | 42 |"), std::string::npos) << md;
  EXPECT_NE(FidelityHtml({&run}).find("<td>stable, not held</td><td>41</td>"), std::string::npos);
  SceneRun none;
  EXPECT_EQ(MissesScore(none), nullptr);
}

TEST(FidelityTest, WithoutVariantsTheReportSaysWhatItNeeds) {
  SceneRun run;
  run.name = "box";
  const std::string md = FidelityMarkdown({&run});
  EXPECT_NE(md.find("needs the dynamic check of every candidate"), std::string::npos) << md;
}

// A run of the six candidates of both_engine_records.h: stable 100-102; Bullet holds 100, 101,
// 103; MuJoCo 100, 103, 104, so 101 and 104 are uncertain; 100's hold has firmness 0.8 (MuJoCo's
// 16 mm), 103's 0.15 (MuJoCo's 3 deg). Every variant scores the same verdicts; the top grasps are
// 100 and 101.
struct BothEnginesRun {
  SceneRun run;
  test::BothEngineRecords candidates;
  explicit BothEnginesRun(bool both) : candidates(both) {
    run.name = "box";
    run.records = candidates.records;
    for (const ModelVariant& v : ModelVariants())
      run.variants.push_back(ScoreVariant(v.name, candidates.pointers, run.records, {0, 1}, DynamicsOptions()));
  }
};

TEST(FidelityTest, WithBothEnginesTheTablesNameTheirGroundTruth) {
  const BothEnginesRun b(true);
  const std::string md = FidelityMarkdown({&b.run});
  EXPECT_NE(md.find("## Against the consensus of Bullet and MuJoCo (both engines; 2 uncertain left out)"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| TP / FP / FN / TN (consensus) | precision (consensus) | recall (consensus) |"),
            std::string::npos) << md;
  // The consensus over 100, 102, 103, 105: one of each; %QS-S: 100 held, 101 uncertain.
  EXPECT_NE(md.find("| paper | box | 3 | 1 / 1 / 1 / 1 | 0.50 | 0.50 | 0.50 | 50% (1/2), 1 uncertain |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("box (2): 101, 104."), std::string::npos) << md;
  EXPECT_NE(md.find("Held: both engines hold (the consensus of Bullet and MuJoCo); the 2 uncertain candidates, "
                    "held by one engine only, are left out."),
            std::string::npos) << md;
  // Each engine alone, the uncertain included: Bullet 2 / 1 / 1 / 2, MuJoCo 1 / 2 / 2 / 1.
  EXPECT_NE(md.find("## Against each engine alone"), std::string::npos) << md;
  EXPECT_NE(md.find("| precision (Bullet) | recall (Bullet) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| robust | box | 2 / 1 / 1 / 2 | 0.67 | 0.67 | 1 / 2 / 2 / 1 | 0.33 | 0.33 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| paper | 50% (1/2), 1 uncertain |"), std::string::npos) << md;  // %QS-S by variant
  // The firmness curve: 100 (0.8) drops out at 0.5, 103 (0.15) at 0.1.
  EXPECT_NE(md.find("## Firmness curve, against the consensus"), std::string::npos) << md;
  EXPECT_NE(md.find("| variant | firmness < 1 (every hold) | < 0.5 | < 0.25 | < 0.1 | < 0.05 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| held candidates | 2 | 1 | 1 | 0 | 0 |"), std::string::npos) << md;
  // No hold firmer than 0.1: recall has nothing to be measured on (n/a), precision is 0.
  EXPECT_NE(md.find("| paper | 0.50/0.50 | 0.00/0.00 | 0.00/0.00 | 0.00/n/a | 0.00/n/a |"), std::string::npos)
      << md;
  const std::string html = FidelityHtml({&b.run});
  EXPECT_NE(html.find("<th>precision (MuJoCo)</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<th>recall (consensus)</th>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h3>Firmness curve, against the consensus</h3>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>held candidates</td><td>2</td><td>1</td>"), std::string::npos) << html;
}

TEST(FidelityTest, WithOneEngineTheTablesSayWhich) {
  const BothEnginesRun b(false);  // Bullet's verdicts only: held 100, 101, 103
  const std::string md = FidelityMarkdown({&b.run});
  EXPECT_NE(md.find("## Against Bullet (the run's one engine)"), std::string::npos) << md;
  EXPECT_NE(md.find("| paper | box | 3 | 2 / 1 / 1 / 2 | 0.67 | 0.67 | 0.67 | 100% (2/2) |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("precision (Bullet)"), std::string::npos) << md;
  EXPECT_EQ(md.find("uncertain"), std::string::npos) << md;  // neither the list nor the engines' table
  EXPECT_EQ(md.find("each engine alone"), std::string::npos) << md;
  EXPECT_NE(md.find("## Firmness curve, against Bullet"), std::string::npos) << md;
  EXPECT_NE(md.find("Held: Bullet's verdict `held`."), std::string::npos) << md;
}

}  // namespace
}  // namespace graspsim
