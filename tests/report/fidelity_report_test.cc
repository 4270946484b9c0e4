// The fidelity report's pages (report/fidelity_report.h): the robust variant's misses listed, and
// what the report says without variants.
#include <gtest/gtest.h>

#include <string>

#include "experiment/fidelity.h"
#include "report/fidelity_report.h"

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

}  // namespace
}  // namespace graspsim
