// Which joint law is right for one tendon over two jointed links (docs/design.md section 14,
// "Closing kinematics"): a free two-link finger's equilibrium against the hand-computed balance.
//
// The tendon of tension alpha runs over pulleys of radius r1 at the proximal joint and r2 at the
// distal one and ends on the distal link; each joint has a torsion spring between the two links
// it joins. Free-body balance about the distal joint, of the distal link alone: the tendon pulls
// with moment r2 alpha, the distal spring resists with k2 (theta2 - theta20). About the proximal
// joint, of both links together: the tendon's moment is r1 alpha (it wraps the proximal pulley;
// the part of it along the proximal link is internal), the proximal spring resists with
// k1 (theta1 - theta10), and the distal spring acts between the two links, so it is internal to
// this body and gives no moment. Hence theta_j = theta0_j + r_j alpha / k_j, the law
// tau_j = r_j alpha - k_j (theta_j - theta0_j) per joint. The same follows from the minimum of the
// potential U = sum_j k_j (theta_j - theta0_j)^2 / 2 - alpha (r1 theta1 + r2 theta2) (the tendon's
// length over the joints falls by r1 theta1 + r2 theta2). A law that also adds the distal spring's
// torque to the proximal joint (GraspIt!'s compliant DOF) counts that internal torque once more:
// its proximal angle, theta1 = (r1 + r2) alpha / k1 from rest, is not a stationary point of U.
#include <gtest/gtest.h>

#include <cmath>

#include "core/actuation.h"
#include "quasistatic/grasp_analysis.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

// dU/dtheta_j for the finger of finger_scene.h (rest 0): k_j theta_j - alpha r_j.
double Gradient(double k, double r, double alpha, double theta) { return k * theta - alpha * r; }

TEST(ClosingKinematicsTest, AFreeTwoLinkFingerSettlesWhereEachJointsOwnTorquesBalance) {
  // r1 = 10 mm, k1 = 0.1 N m/rad; r2 = 6 mm, k2 = 0.06 N m/rad; alpha = 5 N, no object in reach.
  SceneFile scene = test::FingerScene(true, Vec3(1.0, 1.0, 1.0), Vec3(1.1, 1.1, 1.1), 5.0);
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  // By hand: theta1 = 0.010 * 5 / 0.1 = 0.5 rad, theta2 = 0.006 * 5 / 0.06 = 0.5 rad.
  EXPECT_NEAR(r.final_q[0], 0.5, 1e-12);
  EXPECT_NEAR(r.final_q[1], 0.5, 1e-12);
  // Each joint's own torque vanishes there, and so does the gradient of U.
  const VecX tau = ActuationTorque(SceneActuation(scene.scene, scene.options), 5.0, r.final_q);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);
  EXPECT_NEAR(tau[1], 0.0, 1e-12);
  EXPECT_NEAR(Gradient(0.1, 0.010, 5.0, r.final_q[0]), 0.0, 1e-12);
  EXPECT_NEAR(Gradient(0.06, 0.006, 5.0, r.final_q[1]), 0.0, 1e-12);
  // The propagated-spring law's proximal angle, (r1 + r2) alpha / k1 = 0.8 rad, leaves the
  // proximal joint a net torque of r1 alpha - k1 0.8 = -0.03 N m: not an equilibrium.
  const double coupled = (0.010 + 0.006) * 5.0 / 0.1;
  EXPECT_NEAR(coupled, 0.8, 1e-12);
  EXPECT_NEAR(Gradient(0.1, 0.010, 5.0, coupled), 0.03, 1e-12);
}

}  // namespace
}  // namespace graspsim
