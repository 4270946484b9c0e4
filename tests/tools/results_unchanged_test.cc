// Results that a change meant to leave alone stay the same (docs/design.md section 15): the
// first 60 candidates of the mug, analysed and simulated, against the results.json the tree
// gave before its architecture was reshaped (tests/data/golden/). When a model change is meant
// to change results, regenerate the file with the command in tests/data/golden/README.md.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/tools/test_util.h"
#include "report/results_compare.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::MakeTempDir;
using test::ReadFile;

const std::string kBin = GRASPSIM_BINARY_DIR;
const std::string kGolden = std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/golden/mug_first60_results.json";

TEST(ResultsCompareTest, IgnoresTimingsAndVersionAndFindsRealDifferences) {
  const std::string a = R"({"software": {"version": "1"}, "timing": {"s": 1},
      "parameters": {"mu": 1.0}, "candidates": [{"v": "held", "x": 0.5, "timing": {"seconds": 3}}]})";
  const std::string same = R"({"software": {"version": "2"}, "timing": {"s": 9},
      "parameters": {"mu": 1.0, "extra": 3}, "candidates": [{"v": "held", "x": 0.5, "timing": {"seconds": 1}}]})";
  EXPECT_TRUE(CompareResults(a, same).empty());
  const std::string verdict = R"({"parameters": {"mu": 1.0}, "candidates": [{"v": "dropped", "x": 0.5}]})";
  const std::vector<std::string> d = CompareResults(a, verdict);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "/candidates/0/v: \"held\" != \"dropped\"");
  const std::string number = R"({"parameters": {"mu": 1.0}, "candidates": [{"v": "held", "x": 0.5000001}]})";
  EXPECT_EQ(CompareResults(a, number).size(), 1u);
  EXPECT_TRUE(CompareResults(a, number, 1e-6).empty());
  const std::string extra = R"({"parameters": {"mu": 1.0}, "candidates": [{"v": "held", "x": 0.5, "y": 1}]})";
  EXPECT_EQ(CompareResults(a, extra).size(), 1u);  // only the parameters may gain keys
  const std::string fewer = R"({"parameters": {"mu": 1.0}, "candidates": []})";
  EXPECT_EQ(CompareResults(a, fewer).size(), 1u);
  EXPECT_THROW(CompareResults(a, "{not json"), std::invalid_argument);
}

// The figures added since a file was written (a held verdict's firmness, a two-engine run's
// per-engine confusion matrices and uncertain count) may be absent from the expected file; where
// both have them they are compared, and nowhere else may a key be gained.
TEST(ResultsCompareTest, DerivedFiguresMayBeGainedAndAreComparedWhereBothHaveThem) {
  const std::string old_file = R"({"summary": {"confusion": {"stable_held": 1}},
      "candidates": [{"dynamics": {"verdict": "held", "engines": {"bullet": {"verdict": "held"}}}}]})";
  const std::string gained = R"({"summary": {"confusion": {"stable_held": 1, "uncertain": 2},
        "confusion_bullet": {"stable_held": 1}, "confusion_mujoco": {"stable_held": 0}},
      "candidates": [{"dynamics": {"verdict": "held", "firmness": 0.25,
                                   "engines": {"bullet": {"verdict": "held", "firmness": 0.25}}}}]})";
  EXPECT_TRUE(CompareResults(old_file, gained).empty());
  // Present in both: compared.
  std::string other = gained;
  other.replace(other.find("0.25"), 4, "0.50");
  const std::vector<std::string> d = CompareResults(gained, other);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "/candidates/0/dynamics/firmness: 0.25 != 0.5");
  // In the expected file and not the actual one: missing.
  EXPECT_EQ(CompareResults(gained, old_file).size(), 5u);
  // Gained anywhere else: not expected.
  const std::string elsewhere = R"({"summary": {"confusion": {"stable_held": 1}, "uncertain": 2},
      "candidates": [{"firmness": 0.1, "dynamics": {"verdict": "held", "engines": {"bullet": {"verdict": "held"}}}}]})";
  const std::vector<std::string> e = CompareResults(old_file, elsewhere);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "/candidates/0/firmness: not expected");
  EXPECT_EQ(e[1], "/summary/uncertain: not expected");
}

TEST(ResultsUnchangedTest, MugFirst60AsBefore) {
  // Sanitized builds use another optimisation level; bit-identity is a property of the release build.
  if (std::getenv("GRASPSIM_SANITIZED")) GTEST_SKIP() << "compared in the release build only";
  const std::string out = MakeTempDir("graspsim_golden");
  const std::string cmd = "cd " + std::string(GRASPSIM_SOURCE_DIR) + " && " + kBin +
                          "/tools/simulate --scene scenes/mug.yaml --limit 60 --engine bullet --threads 2 --quiet --no-render --out " +
                          out + " > " + out + "/log.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(out + "/log.txt");
  const std::vector<std::string> diffs = CompareResults(ReadFile(kGolden), ReadFile(out + "/mug/results.json"));
  std::string all;
  for (const std::string& d : diffs) all += d + "\n";
  EXPECT_TRUE(diffs.empty()) << all;
  // The command-line form agrees.
  const std::string tool = kBin + "/tools/compare_results " + kGolden + " " + out + "/mug/results.json > " + out +
                           "/cmp.txt 2>&1";
  EXPECT_EQ(std::system(tool.c_str()), 0) << ReadFile(out + "/cmp.txt");
  fs::remove_all(out);
}

}  // namespace
}  // namespace graspsim
