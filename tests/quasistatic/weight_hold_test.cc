// The weight through the hand's compliance (quasistatic/weight_hold.h), on grasps whose settled
// state can be worked out by hand: a two-finger pinch at its friction limit, a one-joint finger
// carrying a box, contacts that would have to pull; and the `quasistatic.weight` switch.
#include <gtest/gtest.h>

#include <cmath>

#include "core/candidates.h"
#include "core/scene.h"
#include "quasistatic/analysis_stage.h"
#include "quasistatic/grasp_analysis.h"
#include "quasistatic/qs_model.h"
#include "quasistatic/weight_hold.h"
#include "tests/core/test_util.h"

namespace graspsim {
namespace {

// A contact at `point` with normal `normal` (into the object), preload `preload` and a Jacobian
// of `joints` columns, all zero unless set.
WeightContact Contact(const Vec3& point, const Vec3& normal, double mu, const Vec3& preload, int joints) {
  WeightContact c;
  c.point = point;
  c.normal = normal;
  c.mu = mu;
  c.preload = preload;
  c.jacobian = Mat3X::Zero(3, joints);
  return c;
}

// A box pinched between two one-joint fingers at x = +-w, each pressing with F along its normal:
// finger 1's joint at (w, -L, 0) with axis z moves the contact point by z x (0, L, 0) = (-L, 0, 0)
// per radian (into the box), finger 2's mirrored; preload torque J^T c0 = F L. The weight acts
// along `weight` (N) at the com, the box's centre (the origin).
WeightProblem Pinch(double force, double mu, const Vec3& weight) {
  const double w = 0.03, length = 0.08;
  WeightProblem p;
  p.contacts.push_back(Contact(Vec3(w, 0, 0), -Vec3::UnitX(), mu, -force * Vec3::UnitX(), 2));
  p.contacts.push_back(Contact(Vec3(-w, 0, 0), Vec3::UnitX(), mu, force * Vec3::UnitX(), 2));
  p.contacts[0].jacobian.col(0) = Vec3(-length, 0, 0);
  p.contacts[1].jacobian.col(1) = Vec3(length, 0, 0);
  p.stiffness = VecX::Constant(2, 0.25);
  p.compliant = {true, true};
  p.weight = weight;
  p.friction_edges = 8;
  return p;
}

TEST(WeightHoldTest, APinchHoldsItsWeightExactlyWhenFrictionCarriesIt) {
  // Normals +-x: FirstTangent picks t0 = n x y = -+z, so a cone edge lies along +z and the k-gon's
  // capacity straight up is mu F per finger. Holding m g needs m g / 2 <= mu F at each finger:
  // boundary m g = 2 mu F = 2 * 0.5 * 2 N = 2 N. The normal forces do not change (the fingers move
  // along x only, the load is along z).
  const double force = 2.0, mu = 0.5, boundary = 2.0 * mu * force;
  const WeightState below = SettleUnderLoad(Pinch(force, mu, Vec3(0, 0, -0.999 * boundary)), 1.0);
  EXPECT_TRUE(below.held) << below.reason;
  ASSERT_EQ(below.forces.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(below.modes[i], ContactMode::kStick);
    EXPECT_NEAR(below.forces[i].z(), 0.999 * boundary / 2.0, 1e-9);  // each finger carries half
    EXPECT_NEAR(std::abs(below.forces[i].x()), force, 1e-9);
  }
  // Stuck, both contact springs share the load: the box sinks by m g / (2 k_c).
  EXPECT_NEAR(below.translation.z(), -0.999 * boundary / (2.0 * 1e4), 1e-12);
  const WeightState above = SettleUnderLoad(Pinch(force, mu, Vec3(0, 0, -1.001 * boundary)), 1.0);
  EXPECT_FALSE(above.held);
  // The margin of a 1 N box is 2 N / 1 N = 2 (bisection to 1e-3).
  EXPECT_NEAR(AnalyzeWeightHold(Pinch(force, mu, Vec3(0, 0, -1.0))).margin, 2.0, 1.1e-3);
}

TEST(WeightHoldTest, APinchLoadedTowardAFaceOfTheConeHoldsLess) {
  // Weight along -(cos(pi/8) z + sin(pi/8) y): for both fingers the friction force points at the
  // middle of a face of the 8-gon, whose capacity there is mu F cos(pi/8): boundary 2 mu F cos(pi/8).
  const double force = 2.0, mu = 0.5, boundary = 2.0 * mu * force * std::cos(kPi / 8);
  const Vec3 down = -(std::cos(kPi / 8) * Vec3::UnitZ() + std::sin(kPi / 8) * Vec3::UnitY());
  EXPECT_NEAR(PolygonFrictionRadius(Vec3::UnitX(), mu, 8, -down), mu * std::cos(kPi / 8), 1e-12);
  EXPECT_TRUE(SettleUnderLoad(Pinch(force, mu, 0.999 * boundary * down), 1.0).held);
  EXPECT_FALSE(SettleUnderLoad(Pinch(force, mu, 1.001 * boundary * down), 1.0).held);
}

TEST(WeightHoldTest, AnUnbalancedPreloadIsLoadOrSupported) {
  // The pinch with unequal preloads F1 = 2 N (finger at +w, pushing -x) and F2 = 1.5 N: the final
  // QP's residual is 0.5 N along -x. As part of the load (`load`) the box moves along -x until both
  // fingers press alike: each finger is its joint spring k / L^2 = 0.25 / 0.08^2 = 39.06 N/m in
  // series with the contact's 1e4 N/m, k_f = 1 / (1e-4 + 0.0256) = 38.91 N/m, and the 0.5 N
  // difference closes at d = (F1 - F2) / (2 k_f) = 6.425 mm. Supported (`supported`), the box
  // does not move along x.
  const double f1 = 2.0, f2 = 1.5, mu = 0.5, weight = 1.0;
  WeightProblem p = Pinch(f1, mu, Vec3(0, 0, -weight));
  p.contacts[1].preload = f2 * Vec3::UnitX();
  const double kf = 1.0 / (1.0 / 1e4 + 0.08 * 0.08 / 0.25);
  const WeightState load = SettleUnderLoad(p, 1.0);
  ASSERT_TRUE(load.held) << load.reason;
  EXPECT_NEAR(load.translation.x(), -(f1 - f2) / (2 * kf), 1e-9);
  EXPECT_NEAR(load.forces[0].x(), -(f1 + f2) / 2, 1e-9);
  EXPECT_NEAR(load.forces[1].x(), (f1 + f2) / 2, 1e-9);
  p.residual_supported = true;
  const WeightState supported = SettleUnderLoad(p, 1.0);
  ASSERT_TRUE(supported.held) << supported.reason;
  EXPECT_NEAR(supported.translation.x(), 0.0, 1e-12);
  EXPECT_NEAR(supported.forces[0].x(), -f1, 1e-9);
  // Supported, each finger carries W / 2 while both stick; the weaker one reaches its limit first,
  // mu F2 = 0.75 N at W = 2 mu F2 = 1.5 N. Beyond it, it slides and the box pivots about the other
  // point contact (no torsion at a point: the weight's moment about it, W w, is met only by
  // 2 w mu F2): it falls. As load the forces even out first, (F1 + F2) / 2 each, and both reach the
  // limit together at W = mu (F1 + F2) = 1.75 N.
  p.weight = Vec3(0, 0, -0.999 * 2 * mu * f2);
  const WeightState below = SettleUnderLoad(p, 1.0);
  ASSERT_TRUE(below.held) << below.reason;
  EXPECT_EQ(below.modes[0], ContactMode::kStick);
  EXPECT_EQ(below.modes[1], ContactMode::kStick);
  EXPECT_NEAR(below.forces[1].z(), 0.999 * mu * f2, 1e-9);
  p.weight = Vec3(0, 0, -1.001 * 2 * mu * f2);
  const WeightState above = SettleUnderLoad(p, 1.0);
  EXPECT_FALSE(above.held);
  p.residual_supported = false;
  EXPECT_TRUE(SettleUnderLoad(p, 1.0).held);  // as load, 1.5 N is well inside
  p.weight = Vec3(0, 0, -0.999 * mu * (f1 + f2));
  EXPECT_TRUE(SettleUnderLoad(p, 1.0).held);
  p.weight = Vec3(0, 0, -1.001 * mu * (f1 + f2));
  EXPECT_FALSE(SettleUnderLoad(p, 1.0).held);
}

TEST(WeightHoldTest, ABoxOnThePalmHeldWithHalfItsContactsSliding) {
  // A box on a fixed palm, four contacts at (+-a, +-a, -h) (normals +z, no preload), the weight
  // W = (0.2, 0, -0.98) N at the com (the origin), mu 0.5 under x = +a and 0.1 under x = -a. Along +-x
  // the 8-gon has an edge (t0 = z x x = y), so the capacity there is mu N. By hand (statics, the
  // normal forces are determined): sum N = 0.98 and the moment about y, -h sum T_x + a (N- - N+) = 0
  // with sum T_x = -0.2 and h = a, gives N+ = 0.295, N- = 0.195 per contact. Stuck, each contact
  // would take 0.05 N of shear (all four at the same height): above 0.1 * 0.195 = 0.0195 under -a,
  // so those slide with 0.0195 N each, and the +a pair carries (0.2 - 0.039) / 2 = 0.0805 N each,
  // inside 0.5 * 0.295; held until mu+ N+ = 0.0805, mu+ = 0.2729.
  const double a = 0.02, h = 0.02;
  auto problem = [&](double mu_plus) {
    WeightProblem p;
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        p.contacts.push_back(Contact(Vec3(sx * a, sy * a, -h), Vec3::UnitZ(), sx > 0 ? mu_plus : 0.1, Vec3::Zero(), 0));
    p.stiffness = VecX::Zero(0);
    p.weight = Vec3(0.2, 0, -0.98);
    return p;
  };
  const WeightState s = SettleUnderLoad(problem(0.5), 1.0);
  ASSERT_TRUE(s.held) << s.reason;
  for (int i = 0; i < 4; ++i) {
    const bool plus = i >= 2;  // contacts 0, 1 under -a; 2, 3 under +a
    EXPECT_EQ(s.modes[i], plus ? ContactMode::kStick : ContactMode::kSlide) << i;
    EXPECT_NEAR(s.forces[i].z(), plus ? 0.295 : 0.195, 1e-9) << i;
    EXPECT_NEAR(s.forces[i].x(), plus ? -0.0805 : -0.0195, 1e-9) << i;
    EXPECT_NEAR(s.forces[i].y(), 0.0, 1e-9) << i;
  }
  EXPECT_TRUE(SettleUnderLoad(problem(0.275), 1.0).held);
  EXPECT_FALSE(SettleUnderLoad(problem(0.27), 1.0).held);
}

TEST(WeightHoldTest, AOneJointFingerSettlesByItsSpring) {
  // A box resting on a one-joint finger: joint at the origin, axis -y (a point (x, 0, 0) moves by
  // (0, 0, x) per radian), four contacts at (xc +- a, +-a, 0) with normals +z (into the box), no
  // preload (the spring at rest). Weight W = 0.981 N at the com (xc, 0, h).
  // By hand: the contact forces sum to W at their centroid (xc, 0), so the joint's balance is
  // k dq + W xc = 0: dq = -W xc / k = -0.981 * 0.05 / 0.5 = -0.0981 rad. The box turns with the link
  // (rotation dq about -y) and sinks by the contact compression W / (4 k_c) on top of it:
  // rotation (0, -dq, 0); com translation dq (-y) x (xc, 0, h) - W / (4 k_c) z = (-dq h, 0, dq xc - W / (4 k_c)).
  const double xc = 0.05, a = 0.01, h = 0.02, k = 0.5, kc = 1e4, weight = 0.981;
  WeightProblem p;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      WeightContact c = Contact(Vec3(xc + sx * a, sy * a, 0), Vec3::UnitZ(), 0.5, Vec3::Zero(), 1);
      c.jacobian.col(0) = (-Vec3::UnitY()).cross(c.point);
      p.contacts.push_back(c);
    }
  p.stiffness = VecX::Constant(1, k);
  p.compliant = {true};
  p.com = Vec3(xc, 0, h);
  p.weight = Vec3(0, 0, -weight);
  p.contact_stiffness = kc;
  const WeightState s = SettleUnderLoad(p, 1.0);
  ASSERT_TRUE(s.held) << s.reason;
  const double dq = -weight * xc / k;
  EXPECT_NEAR(s.joint_deflection[0], dq, 1e-9);
  EXPECT_NEAR(s.rotation.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.rotation.y(), -dq, 1e-9);
  EXPECT_NEAR(s.rotation.z(), 0.0, 1e-9);
  EXPECT_NEAR(s.translation.x(), -dq * h, 1e-9);
  EXPECT_NEAR(s.translation.y(), 0.0, 1e-9);
  EXPECT_NEAR(s.translation.z(), dq * xc - weight / (4 * kc), 1e-9);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.modes[i], ContactMode::kStick);
    EXPECT_NEAR(s.forces[i].z(), weight / 4, 1e-9);  // pure compression, no shear
  }
  // Twice the stiffness, half the deflection.
  p.stiffness[0] = 2 * k;
  EXPECT_NEAR(SettleUnderLoad(p, 1.0).joint_deflection[0], dq / 2, 1e-9);
}

TEST(WeightHoldTest, ContactsThatWouldHaveToPullOpen) {
  // The pinch of the first test plus four palm contacts under the box (normals +z, no preload,
  // fixed), with the weight pulling the box away from the palm (+z, the object upside down). The
  // palm would have to pull: its contacts open, and the pinch alone carries W by friction, W / 2
  // each, held up to 2 mu F = 2 N.
  const double force = 2.0, mu = 0.5;
  for (double weight : {1.5, 2.1}) {
    WeightProblem p = Pinch(force, mu, Vec3(0, 0, weight));
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) p.contacts.push_back(Contact(Vec3(0.01 * sx, 0.01 * sy, -0.02), Vec3::UnitZ(), mu, Vec3::Zero(), 2));
    const WeightState s = SettleUnderLoad(p, 1.0);
    EXPECT_EQ(s.held, weight < 2.0) << weight << ": " << s.reason;
    if (!s.held) continue;
    for (int i = 2; i < 6; ++i) {
      EXPECT_EQ(s.modes[i], ContactMode::kOpen);
      EXPECT_EQ(s.forces[i], Vec3::Zero());
    }
    EXPECT_NEAR(s.forces[0].z(), -weight / 2, 1e-9);
    EXPECT_NEAR(s.forces[1].z(), -weight / 2, 1e-9);
  }
  // The palm alone: every contact opens, nothing holds the box, margin 0.
  WeightProblem palm;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) palm.contacts.push_back(Contact(Vec3(0.01 * sx, 0.01 * sy, -0.02), Vec3::UnitZ(), mu, Vec3::Zero(), 0));
  palm.stiffness = VecX::Zero(0);
  palm.weight = Vec3(0, 0, 1.0);
  const WeightResult r = AnalyzeWeightHold(palm);
  EXPECT_FALSE(r.at_weight.held);
  EXPECT_LT(r.margin, 1e-3);
  // The same palm with the weight into it holds any load up to the cap.
  palm.weight = Vec3(0, 0, -1.0);
  EXPECT_EQ(AnalyzeWeightHold(palm).margin, palm.margin_cap);
}

TEST(WeightHoldTest, TheSwitchKeepsEveryOtherOutcomeAndRejectsOnlyStableGraspsThatDropTheirWeight) {
  // Off by default under both models; on, a grasp is stable exactly when it was stable without the
  // weight and its margin is at least 1; every other outcome is unchanged.
  QuasistaticOptions params;
  EXPECT_FALSE(params.Resolve().weight_hold);
  params.model = AnalysisModel::kReview;
  EXPECT_FALSE(params.Resolve().weight_hold);
  params.weight = WeightStage::kOn;
  EXPECT_TRUE(params.Resolve().weight_hold);

  SceneFile off = LoadSceneFile(test::SourcePath("scenes/mug.yaml"));
  SceneFile on = off;
  on.options.quasistatic.weight = WeightStage::kOn;
  QsWorkspace ws_off(off.scene), ws_on(on.scene);
  const std::vector<Candidate> candidates = GenerateCandidates(off.scene, off.options.planner);
  int stable = 0, dropped = 0;
  for (size_t i = 0; i < candidates.size() && i < 80; ++i) {
    const QsResult a = AnalyzeCandidate(off.scene, off.options.quasistatic, candidates[i], SceneActuation(off.scene, off.options), &ws_off).result;
    const QsResult b = AnalyzeCandidate(on.scene, on.options.quasistatic, candidates[i], SceneActuation(on.scene, on.options), &ws_on).result;
    EXPECT_EQ(a.weight_margin, -1.0);
    if (a.outcome != QsOutcome::kStable) {
      EXPECT_EQ(b.outcome, a.outcome) << i;
      continue;
    }
    ++stable;
    ASSERT_GE(b.weight_margin, 0.0) << i;
    EXPECT_EQ(b.outcome, b.weight_margin >= 1.0 ? QsOutcome::kStable : QsOutcome::kDropsWeight) << i;
    dropped += b.outcome == QsOutcome::kDropsWeight;
  }
  EXPECT_GT(stable, 0);
  RecordProperty("stable_without_weight", stable);
  RecordProperty("drops_weight", dropped);
}

TEST(WeightHoldTest, BalancedJudgesOnlyTheGraspsWhoseFinalQpBalancesTheObject) {
  // weight: balanced is weight: on for a grasp whose final QP leaves at most unbalanced_threshold
  // of force (and threshold x rho of torque) on the object, and weight: off for every other.
  QuasistaticOptions params;
  params.weight = WeightStage::kBalanced;
  EXPECT_TRUE(params.Resolve().weight_hold);
  EXPECT_TRUE(params.Resolve().weight_where_balanced);

  SceneFile off = LoadSceneFile(test::SourcePath("scenes/mug.yaml"));
  off.options.quasistatic.model = AnalysisModel::kReview;  // no closing threshold: stable grasps that push the object too
  SceneFile on = off, balanced = off;
  on.options.quasistatic.weight = WeightStage::kOn;
  balanced.options.quasistatic.weight = WeightStage::kBalanced;
  QsWorkspace ws_off(off.scene), ws_on(on.scene), ws_balanced(balanced.scene);
  const std::vector<Candidate> candidates = GenerateCandidates(off.scene, off.options.planner);
  const double limit = off.options.quasistatic.unbalanced_threshold;
  int judged = 0, not_judged = 0;
  for (size_t i = 0; i < candidates.size() && i < 80; ++i) {
    const QsResult a = AnalyzeCandidate(off.scene, off.options.quasistatic, candidates[i], SceneActuation(off.scene, off.options), &ws_off).result;
    const QsResult b = AnalyzeCandidate(on.scene, on.options.quasistatic, candidates[i], SceneActuation(on.scene, on.options), &ws_on).result;
    const QsResult c = AnalyzeCandidate(balanced.scene, balanced.options.quasistatic, candidates[i], SceneActuation(balanced.scene, balanced.options), &ws_balanced).result;
    if (a.outcome != QsOutcome::kStable) {
      EXPECT_EQ(c.outcome, a.outcome) << i;
      continue;
    }
    if (a.final_unbalanced_force <= limit && a.final_unbalanced_torque <= limit * off.scene.object.rho) {
      ++judged;
      EXPECT_EQ(c.outcome, b.outcome) << i;
      EXPECT_EQ(c.weight_margin, b.weight_margin) << i;
    } else {
      ++not_judged;
      EXPECT_EQ(c.outcome, QsOutcome::kStable) << i;
      EXPECT_EQ(c.weight_margin, -1.0) << i;
    }
  }
  EXPECT_GT(judged, 0);
  EXPECT_GT(not_judged, 0);
  RecordProperty("judged", judged);
  RecordProperty("not_judged", not_judged);
}

}  // namespace
}  // namespace graspsim
