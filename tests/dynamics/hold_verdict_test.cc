// The verdict of the dynamic check on hand-made runs (no physics engine): each rule of
// docs/design.md section 7 with figures worked out by hand.
#include "dynamics/hold_verdict.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The early end of a settled hold (docs/design.md section 7). A run of `close` closing steps and
// a hold of `hold` steps of 1 ms, recorded as the protocol does (com, orientation, links
// touching after every step), early_end on; `com(s)` and `turn(s)` (deg about x) give step s.
template <typename Com, typename Turn>
HoldTrajectory MakeSettlingRun(int close, int hold, Com com, Turn turn, int links = 2) {
  HoldTrajectory t = MakeRun(close, hold, com);
  t.hold_steps = hold;
  t.early_end = true;
  for (int s = 0; s < close + hold; ++s) {
    t.rotation.emplace_back(Eigen::AngleAxisd(Deg2Rad(turn(s)), Vec3::UnitX()));
    t.links.push_back(links);
  }
  t.touching_links.resize(links);
  return t;
}

// Feeds the samples of `full` one by one and stops where the protocol would (HoldShouldStop).
HoldTrajectory Replay(const HoldTrajectory& full, const DynamicsOptions& options) {
  HoldTrajectory cut = full;
  cut.com.clear();
  cut.rotation.clear();
  cut.links.clear();
  for (size_t s = 0; s < full.com.size(); ++s) {
    cut.com.push_back(full.com[s]);
    cut.rotation.push_back(full.rotation[s]);
    cut.links.push_back(full.links[s]);
    if (HoldShouldStop(cut, options)) break;
  }
  cut.steps = static_cast<int>(cut.com.size());
  cut.final_object_in_palm.linear() = cut.rotation.back().toRotationMatrix();
  return cut;
}

TEST(HoldEarlyEndTest, SettledHoldEndsEarlyAsHeld) {
  // The com sags 2 mm along -z over the first 20 hold steps (100 mm/s), then rests. The first
  // 100-step window whose halves both move less than 1 mm/s starts after the sag (one starting
  // at hold sample 19 moves 0.1 mm in its first 50 ms: 2 mm/s): hold samples 20..120, so the
  // hold ends after 120 of its 1500 steps. Moved 2 mm + 0 x 1.38 s < 10 mm (half of 20 mm), no
  // rotation, 2 links touching throughout: held.
  const HoldTrajectory full = MakeSettlingRun(
      100, 1500, [](int s) { return Vec3(0, 0, -2e-3 * std::clamp(s - 99, 0, 20) / 20.0); }, [](int) { return 0.0; });
  const DynamicsOptions options;
  const HoldTrajectory cut = Replay(full, options);
  EXPECT_EQ(cut.steps, 100 + 120);
  EXPECT_EQ(HoldSettled(cut, options), Settled::kHeld);
  const DynamicResult r = JudgeHold(cut, options);
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_EQ(r.steps, 220);
  EXPECT_NEAR(r.displacement, 2e-3, 1e-12);
  EXPECT_EQ(r.slip_speed, 0.0);  // the settled window's rate, not the sag's
  EXPECT_NE(r.message.find("settled, hold ended after 0.12 s"), std::string::npos) << r.message;
  // The whole run gives the same verdict; without early_end nothing ends it before its end.
  EXPECT_EQ(JudgeHold(full, options).verdict, Verdict::kHeld);
  HoldTrajectory off = full;
  off.early_end = false;
  EXPECT_EQ(Replay(off, options).steps, 1600);
}

TEST(HoldEarlyEndTest, SlowCreepEndsEarlyOnlyWhenItsExtrapolationStaysWithinTheLimit) {
  // Creep of 0.9 mm/s along -z from the hold's start, below settle_speed (1 mm/s), steady.
  auto creep = [](int s) { return Vec3(0, 0, -0.9e-3 * 1e-3 * std::max(0, s - 99)); };
  auto still = [](int) { return 0.0; };
  const DynamicsOptions options;
  // A 1.5 s hold: after the first window (100 steps, 0.09 mm) the extrapolation is
  // 0.09 + 0.9 x 1.4 = 1.35 mm < 10 mm: ends there, held.
  const HoldTrajectory short_run = Replay(MakeSettlingRun(100, 1500, creep, still), options);
  EXPECT_EQ(short_run.steps, 200);
  const DynamicResult held = JudgeHold(short_run, options);
  EXPECT_EQ(held.verdict, Verdict::kHeld) << held.message;
  EXPECT_NEAR(held.slip_speed, 0.9e-3, 1e-9);
  // A 30 s hold: moved + rate x remaining = 0.9 mm/s x 30 s = 27 mm > 10 mm at every step, so
  // it never ends early as held. It ends as dropped once moved - rate x remaining =
  // 0.9 (2 t - 30) mm exceeds 1.2 x 20 mm, i.e. t > 28.333 s: at hold step 28334, 25.5 mm moved.
  const HoldTrajectory long_run = Replay(MakeSettlingRun(100, 30000, creep, still), options);
  EXPECT_EQ(long_run.steps, 100 + 28334);
  EXPECT_EQ(HoldSettled(long_run, options), Settled::kOutside);
  const DynamicResult r = JudgeHold(long_run, options);
  EXPECT_EQ(r.verdict, Verdict::kDropped) << r.message;
  EXPECT_NEAR(r.displacement, 0.9e-3 * 28.334, 1e-9);
  // The whole 30 s hold is dropped too: 27 mm > 20 mm (never 50 mm away).
  EXPECT_EQ(JudgeHold(MakeSettlingRun(100, 30000, creep, still), options).verdict, Verdict::kDropped);
}

TEST(HoldEarlyEndTest, FallingEndsDropped) {
  // Free fall from the hold's start: z = -g (k dt)^2 / 2 at hold sample k; 50 mm is passed at
  // k = 101 (50.04 mm; k = 100: 49.05 mm), long before any window could settle.
  const HoldTrajectory full = MakeSettlingRun(
      100, 1500,
      [](int s) {
        const double t = 1e-3 * std::max(0, s - 99);
        return Vec3(0, 0, -0.5 * 9.81 * t * t);
      },
      [](int) { return 0.0; }, 0);
  const DynamicsOptions options;
  const HoldTrajectory cut = Replay(full, options);
  EXPECT_EQ(cut.steps, 100 + 101);
  const DynamicResult r = JudgeHold(cut, options);
  EXPECT_EQ(r.verdict, Verdict::kDropped);
  EXPECT_EQ(r.message, "fell out of the hand during the hold");
}

TEST(HoldEarlyEndTest, SettledTurnedFarBeyondTheLimitEndsDropped) {
  // Turns 25 deg about x over the first 10 hold steps, then rests: 25 deg > 1.2 x 20 deg, so the
  // first settled window (hold samples 10..110) ends the hold: dropped, at 110 hold steps.
  const HoldTrajectory full = MakeSettlingRun(
      100, 1500, [](int) { return Vec3::Zero(); }, [](int s) { return 2.5 * std::clamp(s - 99, 0, 10); });
  const DynamicsOptions options;
  const HoldTrajectory cut = Replay(full, options);
  EXPECT_EQ(cut.steps, 100 + 110);
  EXPECT_EQ(HoldSettled(cut, options), Settled::kOutside);
  const DynamicResult r = JudgeHold(cut, options);
  EXPECT_EQ(r.verdict, Verdict::kDropped) << r.message;
  EXPECT_NEAR(r.rotation_deg, 25.0, 1e-9);
  // 22 deg is within 1.2 x 20 deg: the run goes on to its end (and is dropped there).
  const HoldTrajectory near = MakeSettlingRun(
      100, 1500, [](int) { return Vec3::Zero(); }, [](int s) { return 2.2 * std::clamp(s - 99, 0, 10); });
  EXPECT_EQ(Replay(near, options).steps, 1600);
}

TEST(HoldEarlyEndTest, FewerThanTwoLinksTouchingNeverEndsEarlyAsHeld) {
  // At rest from the start, but one link touching: the held end needs 2 links over the window.
  const HoldTrajectory full =
      MakeSettlingRun(100, 1500, [](int) { return Vec3::Zero(); }, [](int) { return 0.0; }, 1);
  const DynamicsOptions options;
  const HoldTrajectory cut = Replay(full, options);
  EXPECT_EQ(cut.steps, 1600);
  EXPECT_EQ(JudgeHold(cut, options).verdict, Verdict::kDropped);
}

// The early end of a settled closing (docs/design.md section 7). A closing of 1000 steps of 1 ms
// whose ramp ends at step 500, recorded as the protocol does (com, orientation, touching links and
// joint angles after every step), early_end_closing on; `com(s)`, `q(s)` (one joint) and
// `links(s)` (the touching set) give step s.
template <typename Com, typename Joint, typename Links>
HoldTrajectory MakeClosingRun(Com com, Joint q, Links links) {
  HoldTrajectory t;
  t.dt = 0.001;
  t.close_steps = 1000;
  t.ramp_steps = 500;
  t.hold_steps = 1500;
  t.early_end_closing = true;
  for (int s = 0; s < t.close_steps; ++s) {
    t.com.push_back(com(s));
    t.rotation.emplace_back(Eigen::Quaterniond::Identity());
    t.links.push_back(2);
    t.link_set.push_back(links(s));
    t.joint_q.push_back(VecX::Constant(1, q(s)));
  }
  return t;
}

// The samples of `full` one by one, as the protocol records them: the number of closing steps
// taken when ClosingSettled first holds (close_steps when it never does).
int ClosingStepsTaken(const HoldTrajectory& full, const DynamicsOptions& options) {
  HoldTrajectory cut = full;
  cut.com.clear();
  cut.rotation.clear();
  cut.link_set.clear();
  cut.joint_q.clear();
  for (size_t s = 0; s < full.com.size(); ++s) {
    cut.com.push_back(full.com[s]);
    cut.rotation.push_back(full.rotation[s]);
    cut.link_set.push_back(full.link_set[s]);
    cut.joint_q.push_back(full.joint_q[s]);
    if (ClosingSettled(cut, options)) return static_cast<int>(s) + 1;
  }
  return full.close_steps;
}

TEST(ClosingEarlyEndTest, EndsAtTheFirstQuietWindowAfterTheRamp) {
  const DynamicsOptions options;  // window 100 steps (halves of 50), joints below 0.1 rad/s
  auto still = [](int) { return Vec3::Zero(); };
  auto same = [](int) { return std::uint64_t{0b1001}; };
  // The joint turns at 2 rad/s (2 mrad a step) up to step 599, then stops. A half-window passes
  // when its angle changes by less than 0.1 rad/s x 0.05 s = 5 mrad, i.e. fewer than 2.5 moving
  // samples: the first window a..a+100 with 599 - a <= 2 starts at a = 597, so the closing ends
  // after sample 697: 698 steps.
  EXPECT_EQ(ClosingStepsTaken(MakeClosingRun(still, [](int s) { return 0.002 * std::min(s, 599); }, same), options),
            698);
  // Joints still from step 300 on: the window must begin once the tendon is full (sample
  // a >= ramp_steps - 1 = 499), so the closing ends after sample 599: 600 steps.
  EXPECT_EQ(ClosingStepsTaken(MakeClosingRun(still, [](int s) { return 0.002 * std::min(s, 300); }, same), options),
            600);
  // The touching set changes at sample 550 (a third link comes in): the windows ending at 599
  // to 649 contain the change, the first that does not starts at 550 and ends at 650: 651 steps.
  EXPECT_EQ(ClosingStepsTaken(MakeClosingRun(still, [](int) { return 0.0; },
                                             [](int s) { return std::uint64_t{s < 550 ? 0b1001u : 0b1011u}; }),
                              options),
            651);
}

TEST(ClosingEarlyEndTest, AMovingObjectOrAnObjectNearEjectionRunsTheWholeClosing) {
  const DynamicsOptions options;
  auto still = [](int) { return 0.0; };
  auto same = [](int) { return std::uint64_t{1}; };
  // Pushed at 2 mm/s (> settle_speed 1 mm/s) throughout: never settled, 1000 steps.
  EXPECT_EQ(ClosingStepsTaken(MakeClosingRun([](int s) { return Vec3(2e-6 * s, 0, 0); }, still, same), options), 1000);
  // Creeping at 0.9 mm/s from the start: at sample 599 it has moved 0.54 mm, + 0.9 mm/s x 0.4 s
  // still to close = 0.90 mm < 25 mm (half the 5 cm ejection): ends after 600 steps.
  EXPECT_EQ(ClosingStepsTaken(MakeClosingRun([](int s) { return Vec3(0.9e-6 * s, 0, 0); }, still, same), options),
            600);
  // At rest 26 mm from its start (pushed there before step 100): 26 mm > 25 mm, 1000 steps.
  EXPECT_EQ(ClosingStepsTaken(
                MakeClosingRun([](int s) { return Vec3(0.026 * std::min(s, 100) / 100.0, 0, 0); }, still, same),
                options),
            1000);
}

TEST(ClosingEarlyEndTest, NeverWithoutTheSwitchOrWhileTheRampRuns) {
  const DynamicsOptions options;
  HoldTrajectory t = MakeClosingRun([](int) { return Vec3::Zero(); }, [](int) { return 0.0; },
                                    [](int) { return std::uint64_t{1}; });
  EXPECT_EQ(ClosingStepsTaken(t, options), 600);  // at rest from the start: the first full-force window
  t.early_end_closing = false;
  EXPECT_EQ(ClosingStepsTaken(t, options), 1000);
  // The ramp over the whole closing (the full-length protocol): no full-force window before the
  // closing's last sample, which starts the hold anyway.
  t.early_end_closing = true;
  t.ramp_steps = 1000;
  EXPECT_EQ(ClosingStepsTaken(t, options), 1000);
  // Without joint angles recorded the closing runs in full.
  t.ramp_steps = 500;
  t.joint_q.clear();
  EXPECT_FALSE(ClosingSettled(t, options));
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
