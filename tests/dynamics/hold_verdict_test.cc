// The verdict of the dynamic check on hand-made runs (no physics engine): each rule of
// docs/design.md section 7 with figures worked out by hand.
#include "dynamics/hold_verdict.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dynamics/virtual_support.h"

namespace graspsim {
namespace {

using Verdict = DynamicResult::Verdict;

// A run of `close` closing steps and `hold` hold steps of 1 ms, the com at rest at the origin of
// the palm frame, two links touching at the end; `motion(step)` moves the com.
template <typename Motion>
HoldTrajectory MakeRun(int close, int hold, Motion motion) {
  HoldTrajectory t;
  t.dt = 0.001;
  t.close_steps = close;
  for (int s = 0; s < close + hold; ++s) {
    t.com.push_back(motion(s));
    if (s + 1 == close) {
      t.hold_start_com = t.com.back();
      t.hold_start_step = close;
    }
  }
  t.steps = close + hold;
  t.final_q = VecX::Zero(4);
  t.touching_links = {0, 3};
  return t;
}

HoldTrajectory Still(int close, int hold) { return MakeRun(close, hold, [](int) { return Vec3::Zero(); }); }

TEST(HoldVerdictTest, StillAndTouchingIsHeld) {
  const DynamicResult r = JudgeHold(Still(100, 200), DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_EQ(r.displacement, 0.0);
  EXPECT_EQ(r.rotation_deg, 0.0);
  EXPECT_EQ(r.links_touching, 2);
  EXPECT_EQ(r.steps, 300);
  EXPECT_EQ(r.message, "moved 0 mm, 0 deg; 2 links touching; slip 0 mm/s");
}

TEST(HoldVerdictTest, FewerThanTwoLinksIsDropped) {
  HoldTrajectory t = Still(100, 200);
  t.touching_links = {3};
  EXPECT_EQ(JudgeHold(t, DynamicsOptions{}).verdict, Verdict::kDropped);
}

TEST(HoldVerdictTest, CreepBelowTheThresholdIsHeldWithItsSlipSpeed) {
  // 10 mm/s along -z during the hold: 1 s of hold moves it 10 mm (< 20 mm), slip 10 mm/s.
  const HoldTrajectory t = MakeRun(100, 1000, [](int s) { return Vec3(0, 0, s < 100 ? 0.0 : -0.01 * (s - 99) * 0.001); });
  const DynamicResult r = JudgeHold(t, DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_NEAR(r.displacement, 0.010, 1e-12);
  EXPECT_NEAR(r.slip_speed, 0.010, 1e-9);
}

TEST(HoldVerdictTest, MovingBeyondTwoCentimetresIsDroppedEarly) {
  // 30 mm/s over a 2 s hold: 60 mm in all, beyond drop_displacement (50 mm) from hold sample
  // 1667 on (1667 x 0.03 mm > 50 mm > 1666 x 0.03 mm).
  const HoldTrajectory full = MakeRun(100, 2000, [](int s) { return Vec3(0, 0, s < 100 ? 0.0 : -3e-5 * (s - 99)); });
  DynamicsOptions late;
  late.early_exit = false;
  const DynamicResult r = JudgeHold(full, late);
  EXPECT_EQ(r.verdict, Verdict::kDropped);
  EXPECT_NEAR(r.displacement, 0.060, 1e-12);
  // With early exit the protocol stops at the first sample HoldShouldStop flags.
  HoldTrajectory cut = full;
  cut.com.clear();
  for (const Vec3& c : full.com) {
    cut.com.push_back(c);
    if (HoldShouldStop(cut, DynamicsOptions{})) break;
  }
  EXPECT_EQ(cut.com.size(), 100u + 1667u);
  cut.steps = static_cast<int>(cut.com.size());
  const DynamicResult early = JudgeHold(cut, DynamicsOptions{});
  EXPECT_EQ(early.verdict, Verdict::kDropped);
  EXPECT_EQ(early.message, "fell out of the hand during the hold");
}

TEST(HoldVerdictTest, PushedAwayWhileClosingIsEjected) {
  // 60 mm of push by step 3 of the closing.
  HoldTrajectory t = MakeRun(100, 200, [](int s) { return Vec3(s >= 2 ? 0.06 : 0.0, 0, 0); });
  t.com.resize(3);
  t.steps = 3;
  t.hold_start_com = Vec3::Zero();
  t.hold_start_step = 0;
  EXPECT_TRUE(HoldShouldStop(t, DynamicsOptions{}));
  const DynamicResult r = JudgeHold(t, DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kEjected);
  EXPECT_EQ(r.message, "pushed 60 mm while closing (t = 0.003 s)");
  EXPECT_NEAR(r.close_displacement, 0.06, 1e-15);
  // Without early exit the whole run is judged and stays ejected.
  DynamicsOptions late;
  late.early_exit = false;
  const DynamicResult full = JudgeHold(MakeRun(100, 200, [](int s) { return Vec3(s >= 2 ? 0.06 : 0.0, 0, 0); }), late);
  EXPECT_EQ(full.verdict, Verdict::kEjected);
  EXPECT_EQ(full.message, "pushed 60 mm while closing (t = 0.003 s)");
}

TEST(HoldVerdictTest, TurningBeyondTwentyDegreesIsDropped) {
  HoldTrajectory t = Still(100, 200);
  t.final_object_in_palm.linear() = Eigen::AngleAxisd(Deg2Rad(30.0), Vec3::UnitX()).toRotationMatrix();
  const DynamicResult r = JudgeHold(t, DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kDropped);
  EXPECT_NEAR(r.rotation_deg, 30.0, 1e-9);
}

TEST(HoldVerdictTest, EngineFailuresAreSimErrors) {
  HoldTrajectory t = Still(100, 200);
  t.sim_error = "penetration 12 mm at t = 0.2 s";
  DynamicResult r = JudgeHold(t, DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kSimError);
  EXPECT_EQ(r.message, t.sim_error);
  t = Still(100, 200);
  t.final_q[2] = std::numeric_limits<double>::quiet_NaN();
  r = JudgeHold(t, DynamicsOptions{});
  EXPECT_EQ(r.verdict, Verdict::kSimError);
  EXPECT_EQ(r.message, "non-finite joint state");
}

TEST(VirtualSupportTest, SpringWithinTheClampAndTheClampBeyond) {
  // 0.2 kg, moments 1e-4 kg m^2, 1 N over 2 mm: k = 500 N/m (the stability cap 0.25/dt^2 m = 5e4 is far).
  const VirtualSupport s = MakeVirtualSupport(Vec3::Zero(), Mat3::Identity(), 0.2, Vec3::Constant(1e-4), 1.0,
                                              0.1, 0.002, 0.001);
  EXPECT_DOUBLE_EQ(s.k_lin, 500.0);
  EXPECT_DOUBLE_EQ(s.c_lin, 2.0 * std::sqrt(500.0 * 0.2));  // critically damped
  EXPECT_DOUBLE_EQ(s.max_torque, 0.1);                      // 1 N x rho 0.1 m
  EXPECT_DOUBLE_EQ(s.k_rot, 0.1 / (0.002 / 0.1));          // the torque clamp at 2 mm of arc at rho
  Vec3 f, tau;
  s.Wrench(Vec3(0.001, 0, 0), Vec3::Zero(), Mat3::Identity(), Vec3::Zero(), &f, &tau);
  EXPECT_NEAR(f.x(), -0.5, 1e-12);  // 1 mm x 500 N/m, back toward the start
  EXPECT_NEAR(tau.norm(), 0.0, 1e-15);
  s.Wrench(Vec3(0, 0.01, 0), Vec3::Zero(), Mat3::Identity(), Vec3::Zero(), &f, &tau);
  EXPECT_NEAR(f.norm(), 1.0, 1e-12);  // clamped at 1 N
  EXPECT_LT(f.y(), 0.0);
  // Turned 0.1 rad about z: the restoring torque is clamped at 0.1 N m and points along -z.
  s.Wrench(Vec3::Zero(), Vec3::Zero(), Eigen::AngleAxisd(0.1, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero(), &f,
           &tau);
  EXPECT_NEAR(tau.z(), -0.1, 1e-12);
}

TEST(VirtualSupportTest, StiffnessCappedForStability) {
  // A 1 g body: 1 N over 2 mm would give omega dt = sqrt(500 / 0.001) x 0.001 = 0.7 > 0.5.
  const VirtualSupport s = MakeVirtualSupport(Vec3::Zero(), Mat3::Identity(), 0.001, Vec3::Constant(1e-8), 1.0,
                                              0.1, 0.002, 0.001);
  EXPECT_DOUBLE_EQ(s.k_lin, 0.25 / (0.001 * 0.001) * 0.001);
  EXPECT_NEAR(std::sqrt(s.k_lin / 0.001) * 0.001, 0.5, 1e-12);
}

}  // namespace
}  // namespace graspsim
