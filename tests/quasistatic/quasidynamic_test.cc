// The quasi-dynamic model (quasistatic/quasidynamic.h) on the dynamic check's analytic cases
// (tests/dynamics/analytic_test.cc), with answers worked by hand, and its step QP (dense_qp.h)
// against the optimality conditions and an exhaustive active-set oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/actuation.h"
#include "core/run_options.h"
#include "quasistatic/dense_qp.h"
#include "quasistatic/quasidynamic.h"
#include "tests/dynamics/pad_hand.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

using testing_dyn::kLever;
using testing_dyn::kPinchMass;
using testing_dyn::MakePadHand;
using testing_dyn::PalmPose;
using testing_dyn::PinchBox;
using testing_dyn::PinchPalm;
using testing_dyn::TendonFor;
using Verdict = QdRun::Verdict;

constexpr double kG = kStandardGravity;

// --- the step QP ---

// Every subset of at most n rows taken as equalities: the best point meeting all rows is the
// optimum (strict convexity), found without the solver.
VecX BruteForce(const DenseQp& qp) {
  const int n = static_cast<int>(qp.g.size()), m = static_cast<int>(qp.b.size());
  double best = std::numeric_limits<double>::infinity();
  VecX best_x;
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> rows;
    for (int i = 0; i < m; ++i)
      if (mask & (1 << i)) rows.push_back(i);
    if (static_cast<int>(rows.size()) > n) continue;
    const int k = static_cast<int>(rows.size());
    MatX kkt = MatX::Zero(n + k, n + k);
    VecX rhs(n + k);
    kkt.topLeftCorner(n, n) = qp.H;
    rhs.head(n) = -qp.g;
    for (int a = 0; a < k; ++a) {
      kkt.block(0, n + a, n, 1) = -qp.A.row(rows[a]).transpose();
      kkt.block(n + a, 0, 1, n) = qp.A.row(rows[a]);
      rhs(n + a) = qp.b(rows[a]);
    }
    Eigen::FullPivLU<MatX> lu(kkt);
    if (lu.rank() < n + k) continue;
    const VecX x = lu.solve(rhs).head(n);
    if (((qp.A * x - qp.b).array() < -1e-9).any()) continue;
    const double f = 0.5 * x.dot(qp.H * x) + qp.g.dot(x);
    if (f < best) {
      best = f;
      best_x = x;
    }
  }
  return best_x;
}

TEST(DenseQpTest, MatchesTheExhaustiveOracleAndMeetsItsOptimalityConditions) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 4, m = 3 + trial % 8;
    DenseQp qp;
    MatX r(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) r(i, j) = normal(rng);
    qp.H = r * r.transpose() + 0.1 * MatX::Identity(n, n);
    qp.g = VecX(n);
    qp.A = MatX(m, n);
    qp.b = VecX(m);
    for (int i = 0; i < n; ++i) qp.g(i) = normal(rng);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) qp.A(i, j) = normal(rng);
      qp.b(i) = normal(rng) - 1.0;  // the origin-near region is feasible in most trials
    }
    const VecX oracle = BruteForce(qp);
    const DenseQpResult sol = SolveDenseQp(qp);
    if (oracle.size() == 0) {
      EXPECT_NE(sol.status, DenseQpResult::Status::kOptimal) << "trial " << trial;
      continue;
    }
    ASSERT_EQ(sol.status, DenseQpResult::Status::kOptimal) << "trial " << trial << ": " << sol.message;
    ++solved;
    EXPECT_LT((sol.x - oracle).norm(), 1e-7 * (1.0 + oracle.norm())) << "trial " << trial;
    const KktResiduals k = CheckKkt(qp, sol.x, sol.multipliers);
    EXPECT_LT(k.stationarity, 1e-9) << "trial " << trial;
    EXPECT_LT(k.primal, 1e-9) << "trial " << trial;
    EXPECT_LE(k.dual, 0.0) << "trial " << trial;
    EXPECT_LT(k.complementarity, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(solved, 150);
}

TEST(DenseQpTest, DependentRowsAndInfeasibleRows) {
  // min 1/2 |x|^2 - x0 with eight copies of x0 <= 0.5 and two of x1 >= 0.2 (rows repeated, as
  // friction edges of coincident contacts are).
  DenseQp qp;
  qp.H = MatX::Identity(2, 2);
  qp.g = Eigen::Vector2d(-1.0, 0.0);
  qp.A = MatX::Zero(10, 2);
  qp.b = VecX::Zero(10);
  for (int i = 0; i < 8; ++i) {
    qp.A(i, 0) = -1.0;
    qp.b(i) = -0.5;
  }
  qp.A(8, 1) = qp.A(9, 1) = 1.0;
  qp.b(8) = qp.b(9) = 0.2;
  const DenseQpResult sol = SolveDenseQp(qp);
  ASSERT_EQ(sol.status, DenseQpResult::Status::kOptimal) << sol.message;
  EXPECT_NEAR(sol.x(0), 0.5, 1e-12);
  EXPECT_NEAR(sol.x(1), 0.2, 1e-12);
  EXPECT_NEAR(sol.multipliers.head(8).sum(), 0.5, 1e-12);  // the force the copies share
  EXPECT_NEAR(sol.multipliers.tail(2).sum(), 0.2, 1e-12);
  // x0 >= 1 beside x0 <= 0.5: no point meets both.
  qp.A(9, 1) = 0.0;
  qp.A(9, 0) = 1.0;
  qp.b(9) = 1.0;
  EXPECT_EQ(SolveDenseQp(qp).status, DenseQpResult::Status::kInfeasible);
}

// --- the model on the analytic cases ---

SceneFile PadScene(int fingers, bool palm, const Vec3& size, double mass, double mu) {
  SceneFile scene = testing_dyn::MakeBoxScene(MakePadHand(fingers, palm), size, mass, mu);
  scene.options.quasistatic.model = AnalysisModel::kQuasidynamic;
  return scene;
}

QdRun RunPads(const SceneFile& scene, const Pose& palm, const QuasidynamicParams& params = {}) {
  QsWorkspace ws(scene.scene);
  return SimulateQuasidynamic(scene.scene, scene.options.quasistatic, testing_dyn::PadPlacement(scene.scene, palm),
                              SceneActuation(scene.scene, scene.options), &ws, params);
}

QdRun Pinch(double mu, double pad_force, const Pose& palm) {
  SceneFile scene = PadScene(2, false, PinchBox(), kPinchMass, mu);
  scene.options.quasistatic.tendon_force = TendonFor(pad_force);
  const QdRun r = RunPads(scene, palm);
  std::printf("pinch mu %.4f F %.2f N: %s %s (hold %.3f mm, %.2f deg, %d + %d steps)\n", mu, pad_force,
              QdVerdictName(r.verdict), r.message.c_str(), r.figures.displacement * 1e3, r.figures.rotation_deg,
              r.figures.close_steps, r.figures.hold_steps);
  return r;
}

// mu* by bisection between 0.9 and 1.1 times m g / (2 F).
double SwitchingMu(double force, const Pose& palm) {
  const double mu_star = kPinchMass * kG / (2.0 * force);
  double lo = 0.9 * mu_star, hi = 1.1 * mu_star;
  EXPECT_EQ(Pinch(hi, force, palm).verdict, Verdict::kHeld);
  EXPECT_EQ(Pinch(lo, force, palm).verdict, Verdict::kDropped);
  for (int i = 0; i < 4; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Pinch(mid, force, palm).verdict == Verdict::kHeld ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi) / mu_star;
}

// Held above mu* = m g / (2 F), dropped below (gravity along the joint axes).
TEST(QuasidynamicTest, PinchSwitchesAtCoulombFriction) {
  const double ratio = SwitchingMu(2.0, PinchPalm());
  std::printf("switching mu / (m g / (2 F)) = %.3f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.1);
}

// The same pinch hanging from +z: the hand above the box, gravity along +approach, out between
// the fingertips. Too little friction pulls it out.
TEST(QuasidynamicTest, HangingPinchIsPulledOutBelowCoulombFriction) {
  const Pose from_above = PalmPose(-Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 0, kLever));
  const double ratio = SwitchingMu(2.0, from_above);
  std::printf("hanging: switching mu / (m g / (2 F)) = %.3f\n", ratio);
  EXPECT_NEAR(ratio, 1.0, 0.1);
  const QdRun pulled = Pinch(0.5 * kPinchMass * kG / 4.0, 2.0, from_above);
  EXPECT_EQ(pulled.verdict, Verdict::kDropped);
  EXPECT_GT(pulled.figures.displacement, 0.02);
}

// A box resting in the palm (approach from below) needs no friction; the palm carries it.
TEST(QuasidynamicTest, BoxInPalmHeldWithoutFriction) {
  const Vec3 size(PinchBox().x(), 0.04, 0.12);
  SceneFile scene = PadScene(2, true, size, 0.2, 0.0);
  scene.options.quasistatic.tendon_force = TendonFor(1.0);
  const QdRun r = RunPads(scene, PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 0, -0.5 * size.z())));
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  ASSERT_FALSE(r.figures.touching_links.empty());
  EXPECT_TRUE(r.figures.palm_touching);
  EXPECT_LT(r.figures.hold_motion, 0.5) << "held firmly";
}

// One frictionless lever (r 10 mm, L 80 mm, tendon 16 N) pushes a 1 kg box the support holds
// (a bound far above the push): the pad's force is r alpha / L = 2 N along the normal.
TEST(QuasidynamicTest, FingerPushAppliesTorqueOverLever) {
  SceneFile scene = PadScene(1, false, Vec3(0.06, 0.06, 0.06), 1.0, 0.0);
  scene.options.quasistatic.tendon_force = 16.0;
  scene.options.quasistatic.unbalanced_threshold = 100.0;
  QuasidynamicParams params;
  params.max_hold_steps = 0;
  // The pad (joint at x = +0.04, turning toward x = 0) touches the box's +x face at q = 0.
  const Pose palm = PalmPose(-Vec3::UnitZ(), Vec3::UnitX(), Vec3(0.03 + 0.005 - 0.04 + 0.0, 0, kLever + 0.0));
  const QdRun r = RunPads(scene, palm, params);
  ASSERT_FALSE(r.forces.empty()) << QdVerdictName(r.verdict) << " " << r.message;
  Vec3 total = Vec3::Zero();
  for (const Vec3& f : r.forces) total += f;
  std::printf("lever push: %.4f N (r alpha / L = 2 N), %zu contacts\n", total.norm(), r.forces.size());
  EXPECT_NEAR(total.norm(), 0.010 * 16.0 / kLever, 0.03 * 2.0);
}

// The wedge of slip_settle_test.cc held in place (a support bound far above the finger's push):
// a fingertip on a frictionless 45-degree slope slides down it into the corner with the floor and
// rests there, touching both faces.
TEST(QuasidynamicTest, FingertipOnAFrictionlessSlopeSlidesIntoTheCorner) {
  const double vx = -0.110, vz = -0.0292 - vx;
  SceneFile scene = test::FingerScene(true, Vec3(-0.3, -0.05, -0.3), Vec3(-0.29, 0.05, -0.29), 10.0);
  Mesh object;
  auto add_box = [&](const Vec3& size, const Vec3& centre, double angle) {
    Mesh box;
    box.parts.push_back(MakeBoxPart(size));
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::AngleAxisd(angle, Vec3::UnitY()).toRotationMatrix();
    pose.translation() = centre;
    TransformMesh(pose, 1.0, &box);
    object.parts.push_back(box.parts[0]);
  };
  add_box(Vec3(0.1, 0.1, 0.1), Vec3(-0.12, 0, 0.02), kPi / 4);
  add_box(Vec3(0.024, 0.1, 0.05), Vec3(vx - 0.008, 0, vz - 0.025), 0.0);
  scene.scene.object = MakeSceneObject(object, 0.2, "wedge");
  scene.scene.contact.friction = 0.0;
  scene.options.quasistatic.model = AnalysisModel::kQuasidynamic;
  scene.options.quasistatic.unbalanced_threshold = 1e3;
  QuasidynamicParams params;
  params.max_hold_steps = 0;
  params.max_settle_steps = 200;
  QsWorkspace ws(scene.scene);
  const QdRun r = SimulateQuasidynamic(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()),
                                       SceneActuation(scene.scene, scene.options), &ws, params);
  // The corner is at x = -0.110 on the slope {x + z = -0.0292}; the floor {z = 0.0808} ends at x = -0.106.
  bool on_slope = false, on_floor = false;
  for (const QsContact& c : r.contacts) {
    if (std::abs(c.point.x() + c.point.z() + 0.0292) < 2e-4 && std::abs(c.point.x() + 0.110) < 2e-3) on_slope = true;
    if (std::abs(c.point.z() - 0.0808) < 2e-4 && c.point.x() > -0.1102 && c.point.x() < -0.1058) on_floor = true;
  }
  std::printf("wedge: %zu contacts, %d closing steps, object moved %.3g mm\n", r.contacts.size(), r.figures.close_steps,
              r.figures.close_displacement * 1e3);
  EXPECT_TRUE(on_slope);
  EXPECT_TRUE(on_floor);
  EXPECT_LT(r.figures.close_steps, params.ramp_steps + params.max_settle_steps) << "it comes to rest";
  EXPECT_LT(r.figures.close_displacement, 1e-4);
}

}  // namespace
}  // namespace graspsim
