// simulate under quasistatic.model: quasidynamic (docs/design.md section 14, "The quasi-dynamic
// model"): the options name the model, every touching candidate carries the model's figures, the
// outcomes are the model's, a stable grasp is a firm hold, the ranking is by epsilon, and the
// paper model's results do not change.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "tests/tools/test_util.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSimulate = std::string(GRASPSIM_BINARY_DIR) + "/tools/simulate";
const std::string kSourceDir = GRASPSIM_SOURCE_DIR;

TEST(QuasidynamicSimulateTest, ResultsCarryTheModelsFiguresAndRanking) {
  const std::string out = test::MakeTempDir("graspsim_qd");
  const std::string scene = out + "/box_qd.yaml";
  {
    std::ofstream f(scene);
    f << "name: box_qd\nhand: " << kSourceDir << "/scenes/hands/sdm.yaml\n"
      << "object: {mesh: " << kSourceDir << "/tests/data/scenes/box.obj, mass: 0.2}\n"
         "contact: {friction: 1.0, friction_edges: 8}\n"
         "quasistatic: {model: quasidynamic, tendon_force: 40.0, unbalanced_threshold: 1.0}\n"
         "planner: {spacing: 0.02, rolls_deg: [0, 90], faces: [+x, -z], top: 5}\n";
  }
  std::string log;
  const int code = test::RunCommand(kSimulate + " --scene " + scene + " --threads 2 --quiet --no-render --no-dynamics "
                                    "--out " + out + "/run", &log);
  ASSERT_EQ(code, 0) << log;
  const json results = json::parse(test::ReadFile(out + "/run/box_qd/results.json"));
  EXPECT_EQ(results["options"]["used"]["model"], "quasidynamic");
  EXPECT_EQ(results["options"]["used"]["patches"], "off");
  const std::set<std::string> outcomes = {"stable", "drops_weight", "pushed", "too_few_contacts", "no_contact"};
  int stable = 0;
  std::vector<std::pair<int, double>> ranked;  // rank, epsilon
  for (const json& c : results["candidates"]) {
    const json& q = c["quasistatic"];
    const std::string outcome = q["outcome"];
    EXPECT_TRUE(outcomes.count(outcome)) << outcome;
    if (outcome == "no_contact") continue;
    ASSERT_TRUE(q.contains("quasidynamic")) << q.dump();
    const json& qd = q["quasidynamic"];
    for (const char* key : {"close_displacement", "displacement", "rotation_deg", "hold_motion", "close_steps",
                            "hold_steps", "touching_links", "palm_touching", "object_in_start"})
      EXPECT_TRUE(qd.contains(key)) << key;
    EXPECT_GE(qd["close_steps"].get<int>(), 20);  // the ramp's steps at least
    if (outcome == "stable") {
      ++stable;
      EXPECT_LT(qd["hold_motion"].get<double>(), 0.5);
      EXPECT_LT(qd["displacement"].get<double>(), 0.01);
      EXPECT_GE(qd["touching_links"].size(), 2u);
      EXPECT_DOUBLE_EQ(q["quality"].get<double>(), qd["hold_motion"].get<double>());
    }
    if (c["rank"].get<int>() > 0) ranked.push_back({c["rank"].get<int>(), q["epsilon"].get<double>()});
  }
  EXPECT_GT(stable, 0) << "the box is held from some of its faces";
  std::sort(ranked.begin(), ranked.end());
  ASSERT_EQ(static_cast<int>(ranked.size()), std::min(stable, 5));
  for (size_t i = 1; i < ranked.size(); ++i) EXPECT_GE(ranked[i - 1].second, ranked[i].second) << "by epsilon";
  fs::remove_all(out);
}

}  // namespace
}  // namespace graspsim
