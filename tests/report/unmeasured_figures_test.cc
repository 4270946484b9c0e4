// Figures nothing measured (precision with no candidate stable, recall with none held, %G-S and
// %QS-S without dynamics) are "n/a" in the Markdown reports and null in results.json, never 0.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/scene.h"
#include "report/results_io.h"
#include "report/text_format.h"

namespace graspsim {
namespace {

TEST(UnmeasuredFiguresTest, RatiosWithNothingToMeasureAreNotApplicable) {
  EXPECT_EQ(FixedRatio(0, 0, 2), "n/a");
  EXPECT_EQ(FixedRatio(0, 4, 2), "0.00");
  ConfusionMatrix none;
  none.unstable_dropped = 5;  // nothing stable, nothing held
  EXPECT_EQ(PrecisionText(none), "n/a");
  EXPECT_EQ(RecallText(none), "n/a");
  ConfusionMatrix some;
  some.stable_held = 2;
  some.stable_dropped = 2;
  EXPECT_EQ(PrecisionText(some), "0.50");
  EXPECT_EQ(RecallText(some), "1.00");
}

TEST(UnmeasuredFiguresTest, TableTwoAndResultsJsonSayNotApplicable) {
  const SceneFile file = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/box.yaml");
  SceneRun run;  // a run without dynamics: no verdict, nothing ranked held
  run.name = "box";
  const std::string md = Table2Markdown({&run}, false);
  EXPECT_NE(md.find("| box | 0 | 0 | 0 | 0 | n/a | n/a |"), std::string::npos) << md;
  // Every candidate to be checked, but none touched: %G-S has nothing to be measured on.
  EXPECT_NE(Table2Markdown({&run}, true).find("| box | 0 | n/a | 0 | n/a |"), std::string::npos);
  PipelineOptions options;
  options.dynamics = PipelineOptions::DynamicsMode::kNone;
  const nlohmann::json j = nlohmann::json::parse(ResultsJson(file.scene, file.options, run, options));
  const nlohmann::json& s = j["summary"];
  EXPECT_TRUE(s["confusion"]["precision"].is_null()) << s;
  EXPECT_TRUE(s["confusion"]["recall"].is_null()) << s;
  EXPECT_TRUE(s["G_success"].is_null()) << s;
  EXPECT_TRUE(s["QS_success"].is_null()) << s;
  // candidates.csv: a candidate without a dynamic check has no dynamic figures, its time included.
  run.records.emplace_back();
  const std::string csv = CandidatesCsv(file.scene, run);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.substr(row.size() - 8), ",,,,,0,\n") << csv;
}

}  // namespace
}  // namespace graspsim
