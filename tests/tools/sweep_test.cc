// The design sweep: a small sweep end to end, a stopped-and-resumed sweep equal to a straight
// one, and design ratios changing the hand exactly as defined.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/scene.h"
#include "tests/tools/test_util.h"
#include "core/actuation.h"
#include "experiment/design_sweep.h"
#include "report/sweep_outputs.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using test::ReadFile;

SweepOptions SmallSweep(const std::string& dir) {
  SweepOptions o;
  o.torque = ParseRatioRange("0.4:0.6:0.2");
  o.stiffness = ParseRatioRange("0.3:0.6:0.3");
  o.candidates = 12;
  o.threads = 2;
  o.quiet = true;
  o.out_dir = dir;
  return o;
}

const SceneFile& BoxScene() {
  static const SceneFile scene = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/box.yaml");
  return scene;
}

TEST(SweepTest, RangesParseAndRejectNonsense) {
  EXPECT_EQ(ParseRatioRange("0.2:1.0:0.2").Values(), (std::vector<double>{0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(ParseRatioRange("0.1:1:0.1").Values().size(), 10u);
  EXPECT_THROW(ParseRatioRange("0.2-1.0"), std::invalid_argument);
  EXPECT_THROW(ParseRatioRange("1:0.2:0.2"), std::invalid_argument);
  EXPECT_THROW(ParseRatioRange("0.2:1:0"), std::invalid_argument);
}

TEST(SweepTest, DesignRatiosSetTheDistalJointsExactly) {
  const SceneFile scene = BoxScene();
  const Actuation a = WithDesignRatios(scene.scene.hand, SceneActuation(scene.scene, scene.options), 0.8, 0.3);
  for (const Finger& f : scene.scene.hand.fingers) {
    const int p = f.joints[0], d = f.joints[1];
    EXPECT_DOUBLE_EQ(a.moment_arms(p, 0), 0.010);
    EXPECT_DOUBLE_EQ(a.stiffness[p], 0.25);
    EXPECT_DOUBLE_EQ(a.moment_arms(d, 0), 0.8 * 0.010);
    EXPECT_DOUBLE_EQ(a.stiffness[d], 0.3 * 0.25);
    EXPECT_DOUBLE_EQ(a.rest[d], scene.scene.hand.joints[d].rest);
  }
  EXPECT_DOUBLE_EQ(a.torque_ratio, 0.8);
  EXPECT_DOUBLE_EQ(a.stiffness_ratio, 0.3);
  // The scene itself is not changed.
  EXPECT_DOUBLE_EQ(SceneActuation(scene.scene, scene.options).moment_arms(scene.scene.hand.fingers[0].joints[1], 0), 0.006);
}

// A hand of one tendon per finger (scenes/mug_tendons.yaml): the ratios apply within each finger
// and per tendon, r_distal,t = ratio r_root,t, and a cell counts what the one-tendon mug's does
// (both hands' tendons pull 40 N through the same arms).
TEST(SweepTest, SeveralTendonHandTakesTheRatiosPerTendon) {
  const SceneFile one = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml");
  const SceneFile four = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug_tendons.yaml");
  const Actuation a = WithDesignRatios(four.scene.hand, SceneActuation(four.scene, four.options), 0.4, 0.3);
  ASSERT_EQ(a.NumTendons(), 4);
  for (size_t f = 0; f < four.scene.hand.fingers.size(); ++f) {
    const int p = four.scene.hand.fingers[f].joints[0], d = four.scene.hand.fingers[f].joints[1];
    for (int t = 0; t < 4; ++t) {
      EXPECT_DOUBLE_EQ(a.moment_arms(p, t), t == static_cast<int>(f) ? 0.010 : 0.0);
      EXPECT_DOUBLE_EQ(a.moment_arms(d, t), t == static_cast<int>(f) ? 0.4 * 0.010 : 0.0);
    }
    EXPECT_DOUBLE_EQ(a.stiffness[d], 0.3 * 0.25);
  }
  SweepOptions o = SmallSweep("");
  o.candidates = 16;
  const std::vector<std::pair<double, double>> cells = {{0.4, 0.3}, {1.0, 0.6}};
  const std::vector<SweepCell> x = RunCells(one, o, cells), y = RunCells(four, o, cells);
  ASSERT_EQ(x.size(), 2u);
  ASSERT_EQ(y.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(x[i].stable, y[i].stable);
    EXPECT_EQ(x[i].candidates, y[i].candidates);
  }
}

TEST(SweepTest, CandidatesAreAFixedEvenlySpacedChoice) {
  const std::vector<Candidate> a = SweepCandidates(BoxScene().scene, BoxScene().options.planner, 12);
  const std::vector<Candidate> b = SweepCandidates(BoxScene().scene, BoxScene().options.planner, 12);
  ASSERT_EQ(a.size(), 12u);
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].id, b[i].id);
  EXPECT_EQ(a[0].id, 0);
  EXPECT_GT(a[11].id, 90);  // spread over the whole set of 108
  // More than the scene's grid holds: taken from a finer grid, still distinct and deterministic.
  const std::vector<Candidate> many = SweepCandidates(BoxScene().scene, BoxScene().options.planner, 150);
  ASSERT_EQ(many.size(), 150u);
  for (size_t i = 1; i < many.size(); ++i) EXPECT_GT(many[i].id, many[i - 1].id);
}

TEST(SweepTest, SmallSweepEndToEndFilesExistAndAgree) {
  const std::string dir = test::MakeTempDir("graspsim_sweep");
  const SweepOptions o = SmallSweep(dir);
  const std::vector<SweepCell> cells = RunSweep({BoxScene()}, o);
  ASSERT_EQ(cells.size(), 4u);
  const SweepSummary summary = WriteSweepOutputs(cells, o, 1.0);
  for (const char* f : {"sweep.csv", "sweep.json", "best.txt", "heatmap_box.png", "heatmap_average.png"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  const nlohmann::json j = nlohmann::json::parse(ReadFile(dir + "/sweep.json"));
  ASSERT_EQ(j["cells"].size(), 4u);
  int best_count = -1;
  for (size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(j["cells"][i]["stable"].get<int>(), cells[i].stable);
    EXPECT_LE(cells[i].stable, cells[i].candidates);
    best_count = std::max(best_count, cells[i].stable);
  }
  // The best cell holds the largest count (one object: normalized average = count / max).
  for (const SweepCell& c : cells)
    if (c.torque_ratio == summary.best_torque_ratio && c.stiffness_ratio == summary.best_stiffness_ratio)
      EXPECT_EQ(c.stable, best_count);
  EXPECT_DOUBLE_EQ(j["best"]["torque_ratio"].get<double>(), summary.best_torque_ratio);
  std::istringstream csv(ReadFile(dir + "/sweep.csv"));
  int lines = 0;
  for (std::string line; std::getline(csv, line);) lines++;
  EXPECT_EQ(lines, 5);
  fs::remove_all(dir);
}

TEST(SweepTest, StoppedAndResumedEqualsStraightThrough) {
  const std::string straight_dir = test::MakeTempDir("graspsim_sweep"), resumed_dir = test::MakeTempDir("graspsim_sweep");
  const std::vector<SweepCell> straight = RunSweep({BoxScene()}, SmallSweep(straight_dir));
  // Stop after two cells (as an interrupted run would), then run again with the same arguments.
  int finished = 0;
  EXPECT_THROW(RunSweep({BoxScene()}, SmallSweep(resumed_dir),
                        [&](const SweepCell&) {
                          if (++finished == 2) throw std::runtime_error("stopped");
                        }),
               std::runtime_error);
  int rerun = 0;
  const std::vector<SweepCell> resumed =
      RunSweep({BoxScene()}, SmallSweep(resumed_dir), [&](const SweepCell&) { ++rerun; });
  EXPECT_EQ(rerun, 2);  // only the two cells not saved before
  ASSERT_EQ(resumed.size(), straight.size());
  for (size_t i = 0; i < straight.size(); ++i) {
    EXPECT_EQ(resumed[i].torque_ratio, straight[i].torque_ratio);
    EXPECT_EQ(resumed[i].stiffness_ratio, straight[i].stiffness_ratio);
    EXPECT_EQ(resumed[i].stable, straight[i].stable);
  }
  // --fresh runs every cell again.
  SweepOptions fresh = SmallSweep(resumed_dir);
  fresh.fresh = true;
  int again = 0;
  RunSweep({BoxScene()}, fresh, [&](const SweepCell&) { ++again; });
  EXPECT_EQ(again, 4);
  fs::remove_all(straight_dir);
  fs::remove_all(resumed_dir);
}

}  // namespace
}  // namespace graspsim
