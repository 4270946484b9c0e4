// Pose-error robustness (quasistatic/pose_robustness.h): the sample set is the documented one
// (values, bounds, symmetry), a perturbation moves the palm in its own frame, and grasps of the
// SDM-like hand on boxes whose robustness follows from their geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "core/candidates.h"
#include "core/mesh.h"
#include "core/scene.h"
#include "quasistatic/analysis_stage.h"
#include "quasistatic/pose_robustness.h"
#include "quasistatic/qs_model.h"

namespace graspsim {
namespace {

TEST(PoseSamplesTest, HaltonPointsInAntitheticPairs) {
  const double t = 0.005, a = Deg2Rad(5.0);
  const std::vector<PosePerturbation> s = PoseSamples(16, t, a);
  ASSERT_EQ(s.size(), 16u);
  // Halton point 1 in bases 2, 3, 5, 7, 11, 13 is (1/2, 1/3, 1/5, 1/7, 1/11, 1/13); 2u - 1 =
  // (0, -1/3, -3/5, -5/7, -9/11, -11/13). Point 2: (1/4, 2/3, 2/5, 2/7, 2/11, 2/13) ->
  // (-1/2, 1/3, -1/5, -3/7, -7/11, -9/13).
  EXPECT_NEAR(s[0].translation.x(), 0.0, 1e-15);
  EXPECT_NEAR(s[0].translation.y(), -t / 3, 1e-15);
  EXPECT_NEAR(s[0].translation.z(), -0.6 * t, 1e-15);
  EXPECT_NEAR(s[0].rotation.x(), -5.0 / 7 * a, 1e-15);
  EXPECT_NEAR(s[0].rotation.y(), -9.0 / 11 * a, 1e-15);
  EXPECT_NEAR(s[0].rotation.z(), -11.0 / 13 * a, 1e-15);
  EXPECT_NEAR(s[2].translation.x(), -0.5 * t, 1e-15);
  EXPECT_NEAR(s[2].translation.y(), t / 3, 1e-15);
  EXPECT_NEAR(s[2].rotation.z(), -9.0 / 13 * a, 1e-15);
  Vec3 sum_t = Vec3::Zero(), sum_r = Vec3::Zero();
  std::set<std::tuple<double, double, double, double, double, double>> distinct;
  for (size_t k = 0; k < s.size(); ++k) {
    // Each component within its bound.
    for (int d = 0; d < 3; ++d) {
      EXPECT_LE(std::abs(s[k].translation[d]), t) << k;
      EXPECT_LE(std::abs(s[k].rotation[d]), a) << k;
    }
    // Sample 2m + 1 is sample 2m negated: the set is symmetric and its mean is the nominal pose.
    if (k % 2 == 1) {
      EXPECT_EQ(s[k].translation, -s[k - 1].translation) << k;
      EXPECT_EQ(s[k].rotation, -s[k - 1].rotation) << k;
    }
    sum_t += s[k].translation;
    sum_r += s[k].rotation;
    distinct.insert({s[k].translation.x(), s[k].translation.y(), s[k].translation.z(), s[k].rotation.x(),
                     s[k].rotation.y(), s[k].rotation.z()});
  }
  EXPECT_LT(sum_t.norm(), 1e-15);
  EXPECT_LT(sum_r.norm(), 1e-15);
  EXPECT_EQ(distinct.size(), 16u);
  // Deterministic, and a prefix of a longer set.
  const std::vector<PosePerturbation> longer = PoseSamples(20, t, a);
  for (size_t k = 0; k < s.size(); ++k) EXPECT_EQ(longer[k].rotation, s[k].rotation);
  EXPECT_TRUE(PoseSamples(0, t, a).empty());
}

TEST(PoseSamplesTest, APerturbationMovesThePalmInItsOwnFrame) {
  // Palm at (0, 0, 1) turned 90 deg about x (its y is the world z, its z the world -y); the
  // perturbation: 1 mm along the palm's y and 90 deg about the palm's z. Position: (0, 0, 1) +
  // 0.001 * palm y = (0, 0, 1.001); rotation: R_x(90) R_z(90) maps x to (0, 0, 1).
  Pose palm = Pose::Identity();
  palm.linear() = Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()).toRotationMatrix();
  palm.translation() = Vec3(0, 0, 1);
  PosePerturbation p;
  p.translation = Vec3(0, 0.001, 0);
  p.rotation = Vec3(0, 0, kPi / 2);
  const Pose moved = PerturbPalm(palm, p);
  EXPECT_LT((moved.translation() - Vec3(0, 0, 1.001)).norm(), 1e-12);
  EXPECT_LT((moved.linear().col(0) - Vec3(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((PerturbPalm(palm, PosePerturbation{}).matrix() - palm.matrix()).norm(), 1e-15);
}

// The SDM-like hand over a box (tests/data/scenes/box.yaml, its 60 mm cube unless `size` is
// given) approaching the top face with roll 0, its palm centre shifted `dx` along x from the
// face's centre; the robust model (16 samples, +-5 mm, +-5 deg).
struct TopGrasp {
  SceneFile scene;
  Candidate candidate;
};

TopGrasp TopOfBox(double dx, const Vec3& size = Vec3(0.06, 0.06, 0.06)) {
  TopGrasp g;
  g.scene = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/scenes/box.yaml");
  Mesh box;
  box.parts.push_back(MakeBoxPart(size));
  g.scene.scene.object = MakeSceneObject(box, 0.2, "box");
  g.scene.options.quasistatic.model = AnalysisModel::kRobust;
  g.scene.options.planner.faces = {"+z"};
  g.scene.options.planner.rolls_deg = {0.0};
  g.candidate = GenerateCandidates(g.scene.scene, g.scene.options.planner).at(0);
  const Vec3 shift(dx - g.candidate.face_point.x(), -g.candidate.face_point.y(), 0.0);
  g.candidate.start.translation() += shift;
  g.candidate.face_point += shift;
  return g;
}

QsResult AnalyzeWithRobustness(const TopGrasp& g) {
  QsWorkspace ws(g.scene.scene);
  const Placement placement = Place(g.scene.scene, g.candidate, g.scene.options.quasistatic.contact_tolerance, ws.world());
  const QsResult r =
      AnalyzePlaced(g.scene.scene, g.scene.options.quasistatic, g.candidate, placement, SceneActuation(g.scene.scene, g.scene.options), &ws);
  return r;
}

TEST(PoseRobustnessTest, ACentredGraspOfTheCubeStaysStableUnderEveryPerturbation) {
  // Centred on the 60 mm cube: the palm rests on the top face and the two finger pairs (roots at
  // x = +-40 mm, 10 mm outside the faces x = +-30 mm) close on the opposite faces x = +-30 mm,
  // every one of the nine links touching. Perturbed by at most 4.4 mm along x (the samples'
  // largest |x|, 7/8 of 5 mm) and 5 deg, both pairs still close on their faces, the palm on the top:
  // every sample stable, robustness 16/16.
  const QsResult r = AnalyzeWithRobustness(TopOfBox(0.0));
  ASSERT_EQ(r.outcome, QsOutcome::kStable) << r.message;
  EXPECT_EQ(r.num_links, 9);
  EXPECT_EQ(r.robustness, 1.0);
}

TEST(PoseRobustnessTest, AGraspAtTheCubesEdgeIsLessRobust) {
  // Shifted 20 mm toward +x the -x pair's roots are at x = -20 mm, over the top face: they land on
  // it and the palm stays clear; the +x pair wraps the +x edge. 25 mm (the nominal pose moved by
  // 5 mm along x) already slips at the final QP, so part of the samples toward +x fail.
  const QsResult edge = AnalyzeWithRobustness(TopOfBox(0.020));
  ASSERT_EQ(edge.outcome, QsOutcome::kStable) << edge.message;
  EXPECT_GT(edge.robustness, 0.0);
  EXPECT_LT(edge.robustness, 1.0);
  EXPECT_EQ(std::round(edge.robustness * 16), edge.robustness * 16);  // a share of 16 samples
  const QsResult beyond = AnalyzeWithRobustness(TopOfBox(0.025));
  EXPECT_NE(beyond.outcome, QsOutcome::kStable);
  EXPECT_LT(beyond.robustness, 0.0);  // computed for stable grasps only
}

TEST(PoseRobustnessTest, AFingertipPinchStableOnlyBySymmetryHasRobustnessZero) {
  // A 40 x 120 x 160 mm box: the palm on the top face, the four distal links on the faces
  // x = +-20 mm. Exactly centred, the two pairs' pushes balance; 2.5 mm off centre they do not and
  // the grasp slips, so no sample (none is the nominal pose: Halton point 0 is skipped) is stable.
  const Vec3 tall(0.04, 0.12, 0.16);
  const QsResult centred = AnalyzeWithRobustness(TopOfBox(0.0, tall));
  ASSERT_EQ(centred.outcome, QsOutcome::kStable) << centred.message;
  EXPECT_EQ(AnalyzeWithRobustness(TopOfBox(0.0025, tall)).outcome, QsOutcome::kFinalSlip);
  EXPECT_EQ(centred.robustness, 0.0);
}

TEST(PoseRobustnessTest, NotComputedWithoutPoseSamples) {
  TopGrasp g = TopOfBox(0.0);
  g.scene.options.quasistatic.model = AnalysisModel::kReview;  // the review model has no pose samples
  EXPECT_EQ(g.scene.options.quasistatic.Resolve().pose_samples, 0);
  EXPECT_LT(AnalyzeWithRobustness(g).robustness, 0.0);
  g.scene.options.quasistatic.pose_samples = 4;  // an explicit count overrides the model
  EXPECT_EQ(g.scene.options.quasistatic.Resolve().pose_samples, 4);
  const double r = AnalyzeWithRobustness(g).robustness;
  EXPECT_EQ(r, 1.0);  // the first four samples of the centred grasp above
  g.scene.options.quasistatic.model = AnalysisModel::kRobust;
  g.scene.options.quasistatic.pose_samples = 0;
  EXPECT_LT(AnalyzeWithRobustness(g).robustness, 0.0);
}

}  // namespace
}  // namespace graspsim
