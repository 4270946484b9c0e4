// The model variants of the fidelity report (tools/lib/fidelity.h): the table's names and what
// each variant's scene resolves to, and the overrides the table may not hold.
#include <gtest/gtest.h>

#include <stdexcept>

#include "quasistatic/qs_model.h"
#include "tools/lib/fidelity.h"

namespace graspsim {
namespace {

TEST(FidelityTest, TheVariantsAndWhatTheirScenesResolveTo) {
  std::vector<std::string> names;
  for (const ModelVariant& v : ModelVariants()) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"paper", "review", "+pose", "+weight", "robust",
                                                       "review+patches", "robust+patches"}));
  Scene scene;  // the defaults: the paper model
  scene.quasistatic.tendon_force = 30.0;
  const Scene paper = VariantScene(scene, ModelVariants()[0]);
  const Scene review = VariantScene(scene, ModelVariants()[1]);
  const Scene pose = VariantScene(scene, ModelVariants()[2]);
  const Scene weight = VariantScene(scene, ModelVariants()[3]);
  const Scene robust = VariantScene(scene, ModelVariants()[4]);
  const Scene review_patches = VariantScene(scene, ModelVariants()[5]);
  const Scene robust_patches = VariantScene(scene, ModelVariants()[6]);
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

TEST(FidelityTest, WithoutVariantsTheReportSaysWhatItNeeds) {
  SceneRun run;
  run.name = "box";
  const std::string md = FidelityMarkdown({&run});
  EXPECT_NE(md.find("needs the dynamic check of every candidate"), std::string::npos) << md;
}

}  // namespace
}  // namespace graspsim
