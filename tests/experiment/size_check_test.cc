// The size of a run is known, and bounded, before its candidates are made: CandidateCount is
// GenerateCandidates' count, a scene beyond the bounds is refused naming the object's size, its
// scale, the spacing and the flag to go on, and an object far outside the hand's reach is warned.
#include "experiment/size_check.h"

#include <gtest/gtest.h>

#include <chrono>

#include "core/candidates.h"
#include "core/error.h"
#include "experiment/pipeline.h"
#include "tests/core/scene_text.h"

namespace graspsim {
namespace {

using test::SceneText;
using test::SourcePath;
using test::TempDir;

SceneFile Load(const TempDir& dir, const std::string& extra, const std::string& object_extra = "") {
  const std::string text = "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") + "\nobject: {mesh: " +
                           SourcePath("tests/data/scenes/box.obj") + ", mass: 0.2" + object_extra + "}\n" + extra;
  return LoadSceneFile(dir.Write("s.yaml", text));
}

TEST(SizeCheckTest, TheCountIsGenerateCandidatesCount) {
  TempDir dir;
  const SceneFile file = Load(dir, "");
  for (double spacing : {0.004, 0.01, 0.025, 0.07, 1.0})
    for (const std::vector<std::string>& faces :
         {std::vector<std::string>{"+x", "-x", "+y", "-y", "+z", "-z"}, std::vector<std::string>{"+y", "-z"}}) {
      PlannerOptions planner = file.options.planner;
      planner.spacing = spacing;
      planner.faces = faces;
      planner.rolls_deg = {0.0, 45.0, 90.0};
      EXPECT_EQ(CandidateCount(file.scene, planner), static_cast<double>(GenerateCandidates(file.scene, planner).size()))
          << spacing;
    }
}

TEST(SizeCheckTest, AFineSpacingIsRefusedBeforeAnyCandidateIsMade) {
  TempDir dir;
  const SceneFile file = Load(dir, "planner: {spacing: 0.00002}\n");
  const SizeEstimate e = EstimateSize(file.scene, file.options.planner);
  EXPECT_GT(e.candidates, kMaxCandidates);
  EXPECT_FALSE(e.WithinBounds());
  const auto t0 = std::chrono::steady_clock::now();
  try {
    RunScene(file.scene, file.options, PipelineOptions{});
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string m = error.what();
    for (const char* part : {"s.yaml: too large to run: ", " candidates, memory estimate ", "the object is ",
                             "(object.scale 1)", "planner.spacing 2e-05 m", "--no-size-limit", "size_limit=False"})
      EXPECT_NE(m.find(part), std::string::npos) << part << " not in " << m;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_TRUE(EstimateSize(Load(dir, "").scene, PlannerOptions{}).WithinBounds());
}

TEST(SizeCheckTest, AMeshInOtherUnitsIsRefusedAndWarnedAsOutOfReach) {
  TempDir dir;
  const SceneFile big = Load(dir, "", ", scale: 1000");
  ASSERT_FALSE(big.scene.warnings.empty());
  EXPECT_NE(big.scene.warnings.back().find("larger than the hand's reach"), std::string::npos)
      << big.scene.warnings.back();
  EXPECT_THROW(CheckSize(big.scene, big.options.planner), InputError);
  const SceneFile small = Load(dir, "", ", scale: 0.001");
  ASSERT_FALSE(small.scene.warnings.empty());
  EXPECT_NE(small.scene.warnings.back().find("smaller than the hand's reach"), std::string::npos);
  EXPECT_TRUE(Load(dir, "").scene.warnings.empty());
}

}  // namespace
}  // namespace graspsim
