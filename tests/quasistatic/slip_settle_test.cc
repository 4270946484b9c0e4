// Slip that settles: the slide's projection by hand, and a fingertip sliding on a wedge.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "quasistatic/slip_settle.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

// The two-joint finger of finger_scene.h before a union of boxes, each {size, centre, rotation
// about the y axis (rad)}.
struct TiltedBox { Vec3 size; Vec3 centre; double angle; };
SceneFile FingerBeforeTiltedBoxes(const std::vector<TiltedBox>& boxes, double tendon_force, double mu) {
  SceneFile scene = test::FingerScene(true, Vec3(-0.3, -0.05, -0.3), Vec3(-0.29, 0.05, -0.29), tendon_force);
  Mesh object;
  for (const TiltedBox& b : boxes) {
    Mesh box;
    box.parts.push_back(MakeBoxPart(b.size));
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::AngleAxisd(b.angle, Vec3::UnitY()).toRotationMatrix();
    pose.translation() = b.centre;
    TransformMesh(pose, 1.0, &box);
    object.parts.push_back(box.parts[0]);
  }
  scene.scene.object = MakeSceneObject(object, 0.2, "wedge");
  scene.scene.contact.friction = mu;
  return scene;
}

TEST(SlipSettleTest, ProjectionWithoutConstraintsIsTheSpringsDisplacement) {
  SlideProblem p;
  p.residual = Eigen::Vector2d(1.0, -0.5);
  p.stiffness = Eigen::Vector2d(2.0, 0.5);
  p.constraints.resize(0, 2);
  const SlideDirection d = ProjectSlide(p);
  EXPECT_NEAR(d.dq[0], 0.5, 1e-15);  // r / k
  EXPECT_NEAR(d.dq[1], -1.0, 1e-15);
}

TEST(SlipSettleTest, ProjectionByHand) {
  SlideProblem p;
  p.residual = Eigen::Vector2d(1.0, 0.0);
  p.stiffness = Eigen::Vector2d(1.0, 1.0);
  // A constraint the residual pushes straight into: no motion, multiplier = |r|.
  p.constraints = MatX(1, 2);
  p.constraints << 1.0, 0.0;
  SlideDirection d = ProjectSlide(p);
  EXPECT_NEAR(d.dq.norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.multipliers[0], 1.0, 1e-12);
  // A constraint the residual pulls away from: inactive.
  p.constraints << -1.0, 0.0;
  d = ProjectSlide(p);
  EXPECT_NEAR(d.dq[0], 1.0, 1e-12);
  EXPECT_NEAR(d.dq[1], 0.0, 1e-12);
  EXPECT_EQ(d.multipliers[0], 0.0);
  // Along the constraint dq1 + dq2 <= 0 with K = diag(2, 1): K^-1 = (1/2, 1), H = 3/2,
  // A K^-1 r = 1/2, lambda = 1/3, dq = K^-1 (r - A^T lambda) = (1/3, -1/3).
  p.stiffness = Eigen::Vector2d(2.0, 1.0);
  p.constraints << 1.0, 1.0;
  d = ProjectSlide(p);
  EXPECT_NEAR(d.multipliers[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(d.dq[0], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(d.dq[1], -1.0 / 3.0, 1e-12);
  // Two constraints that together block every motion the residual asks for.
  p.constraints = MatX(2, 2);
  p.constraints << 1.0, 1.0, 1.0, -1.0;
  d = ProjectSlide(p);
  EXPECT_NEAR(d.dq.norm(), 0.0, 1e-10);
}

// The wedge: a 45-degree slope {x + z = -0.0292} (a 0.1 m box turned 45 degrees about y, its
// face normal (1, 0, 1)/sqrt 2) meeting a floor {z = 0.0808} that ends at x = -0.106, so the
// two make a concave corner at x = -0.110. The two-joint finger of finger_scene.h (flexing toward
// -x) lands with its distal tip on the slope at 10 N.
SceneFile Wedge(double mu) {
  const double vx = -0.110, vz = -0.0292 - vx;
  return FingerBeforeTiltedBoxes({{Vec3(0.1, 0.1, 0.1), Vec3(-0.12, 0, 0.02), kPi / 4},
                                  {Vec3(0.024, 0.1, 0.05), Vec3(vx - 0.008, 0, vz - 0.025), 0.0}},
                                 10.0, mu);
}

QsResult AnalyzeWedge(const char* slip, double mu) {
  SceneFile scene = Wedge(mu);
  EXPECT_TRUE(StringToOption(slip, &scene.options.quasistatic.slip));
  QsWorkspace ws(scene.scene);
  return Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
}

TEST(SlipSettleTest, FingertipSlidesDownTheWedgeIntoTheCornerAndHolds) {
  // Without friction, one contact on the slope cannot balance two joints: the tendon's torques
  // (0.1 - 0.1 q1, 0.06 - 0.06 q2) N m ask for a force off the slope's normal.
  const QsResult rejected = AnalyzeWedge("reject", 0.0);
  EXPECT_EQ(rejected.outcome, QsOutcome::kFinalSlip) << rejected.message;
  ASSERT_EQ(rejected.contacts.size(), 1u);
  const Vec3 start = rejected.contacts[0].point;
  EXPECT_NEAR(start.x() + start.z(), -0.0292, 2e-4);  // on the slope

  const QsResult settled = AnalyzeWedge("settle", 0.0);
  // The final QP is feasible: the one-link verdict, not a slip.
  EXPECT_EQ(settled.outcome, QsOutcome::kTooFewContacts) << settled.message;
  ASSERT_FALSE(settled.events.empty());
  EXPECT_EQ(settled.events.back().qp_status, QpStatus::kOptimal);
  EXPECT_EQ(settled.slides, 1);
  EXPECT_GT(settled.slide_steps, 1);
  // It touches both faces of the corner: the tip still on the slope, lower down (it slid toward
  // the corner, +x and -z), and the distal link resting on the floor's edge (x = -0.106, z = 0.0808).
  ASSERT_EQ(settled.contacts.size(), 2u);
  const QsContact* slope = nullptr;
  const QsContact* floor = nullptr;
  for (const QsContact& c : settled.contacts)
    (c.normal.isApprox(Vec3(-std::sqrt(0.5), 0, -std::sqrt(0.5)), 1e-6) ? slope : floor) = &c;
  ASSERT_NE(slope, nullptr);
  ASSERT_NE(floor, nullptr);
  EXPECT_NEAR(slope->point.x() + slope->point.z(), -0.0292, 2e-4);
  EXPECT_GT(slope->point.x(), start.x() + 1e-3);
  EXPECT_LT(slope->point.z(), start.z() - 1e-3);
  EXPECT_NEAR(floor->point.x(), -0.106, 1e-6);
  EXPECT_NEAR(floor->point.z(), 0.0808, 1e-6);
  // Independent check of the balance without friction: the two normal forces lambda solve
  // [J^T n_slope, J^T n_floor] lambda = tau (two joints, two unknowns) with lambda >= 0.
  const SceneFile scene = Wedge(0.0);
  std::vector<Pose> poses;
  ForwardKinematics(scene.scene.hand, Pose::Identity(), settled.final_q, &poses);
  const int distal = scene.scene.hand.LinkIndex("distal");
  Eigen::Matrix2d a;
  a.col(0) = (PointJacobian(scene.scene.hand, poses, distal, slope->point).transpose() * slope->normal).head<2>();
  a.col(1) = (PointJacobian(scene.scene.hand, poses, distal, floor->point).transpose() * floor->normal).head<2>();
  const Eigen::Vector2d tau(0.010 * 10.0 - 0.1 * settled.final_q[0], 0.006 * 10.0 - 0.06 * settled.final_q[1]);
  const Eigen::Vector2d lambda = a.fullPivLu().solve(tau);
  EXPECT_LT((a * lambda - tau).norm(), 1e-9 * tau.norm());
  EXPECT_GE(lambda[0], -1e-6);
  EXPECT_GE(lambda[1], -1e-6);
}

TEST(SlipSettleTest, OnTheSlopeAloneFrictionBalancesTheFingerPartWay) {
  // The slope without the floor, mu = 0.2: the finger slips where it lands, slides down the slope
  // and balances on it once the springs have turned the force it needs into the friction cone.
  SceneFile scene = FingerBeforeTiltedBoxes({{Vec3(0.1, 0.1, 0.1), Vec3(-0.12, 0, 0.02), kPi / 4}}, 10.0, 0.2);
  scene.options.quasistatic.slip = Slip::kReject;
  QsWorkspace ws(scene.scene);
  const QsResult rejected = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  EXPECT_EQ(rejected.outcome, QsOutcome::kFinalSlip);
  ASSERT_EQ(rejected.contacts.size(), 1u);
  scene.options.quasistatic.slip = Slip::kSettle;
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  EXPECT_EQ(r.outcome, QsOutcome::kTooFewContacts) << r.message;
  ASSERT_EQ(r.contacts.size(), 1u);
  const Vec3 p = r.contacts[0].point, p0 = rejected.contacts[0].point;
  EXPECT_NEAR(p.x() + p.z(), -0.0292, 2e-4);
  EXPECT_GT(p.x(), p0.x() + 1e-3);  // down the slope
  // In balance the contact force lies inside the cone: the QP's final figures exist.
  EXPECT_EQ(r.events.back().qp_status, QpStatus::kOptimal);
}

}  // namespace
}  // namespace graspsim
