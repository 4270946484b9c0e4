// Analytic validation of the dynamic check, for every engine (docs/design.md section 7a): cases
// whose answer is known on paper, built from small hands of rigid levers.
//   - a box pinched between two pads with normal force F each is held for mu > m g / (2 F) and
//     dropped below; the switching mu is found by bisection and must be within 10% of it;
//   - a box resting in the palm is held at mu = 0;
//   - one finger pushing a box that rests on the table applies F = r alpha / L;
//   - a held pinch creeps less than 0.1 mm/s;
//   - a free object falls with g;
//   - flat pads on a mesh cube hold above their friction limit (several contacts per pair).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/actuation.h"
#include "core/placement.h"
#include "core/scene_params.h"
#include "dynamics/dynamic_grasp.h"
#include "dynamics/engine_world.h"
#include "tests/dynamics/pad_hand.h"

namespace graspsim {
namespace {

using testing_dyn::BoxLink;
using testing_dyn::kJointX;
using testing_dyn::kLever;
using testing_dyn::kMomentArm;
using testing_dyn::kPadRadius;
using testing_dyn::kPinchMass;
using testing_dyn::MakePadHand;
using testing_dyn::PalmPose;
using testing_dyn::PinchBox;
using testing_dyn::PinchPalm;
using testing_dyn::TendonFor;
using Verdict = DynamicResult::Verdict;

constexpr double kG = 9.81;
SceneFile BoxScene(const Hand& hand, const Vec3& size, double mass, double mu, DynamicsEngine engine) {
  SceneFile scene = testing_dyn::MakeBoxScene(hand, size, mass, mu);
  scene.options.dynamics.engine = engine;
  return scene;
}

class AnalyticTest : public ::testing::TestWithParam<DynamicsEngine> {
 protected:
  const char* engine() const { return OptionToString(GetParam()); }

  DynamicResult Pinch(double mu, double pad_force) {
    SceneFile scene = BoxScene(MakePadHand(2, false), PinchBox(), kPinchMass, mu, GetParam());
    scene.options.quasistatic.tendon_force = TendonFor(pad_force);
    GraspSimulator sim(scene.scene, scene.options);
    const DynamicResult r = sim.Simulate(testing_dyn::PadPlacement(scene.scene, PinchPalm()), SceneActuation(scene.scene, scene.options));
    std::printf("[%s] pinch mu %.4f F %.2f N: %s, %s; pen %.3f mm\n", engine(), mu, pad_force, VerdictName(r.verdict),
                r.message.c_str(), r.max_penetration * 1e3);
    return r;
  }
};

// Held above mu* = m g / (2 F), dropped below; the switch found by bisection within 10%.
TEST_P(AnalyticTest, PinchSwitchesAtCoulombFriction) {
  const double force = 2.0;
  const double mu_star = kPinchMass * kG / (2.0 * force);
  double lo = 0.9 * mu_star, hi = 1.1 * mu_star;
  const DynamicResult above = Pinch(hi, force);
  const DynamicResult below = Pinch(lo, force);
  EXPECT_EQ(above.verdict, Verdict::kHeld) << "at mu = 1.1 m g / (2 F): " << above.message;
  EXPECT_EQ(below.verdict, Verdict::kDropped) << "at mu = 0.9 m g / (2 F): " << below.message;
  if (above.verdict != Verdict::kHeld || below.verdict != Verdict::kDropped) return;
  for (int i = 0; i < 4; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Pinch(mid, force).verdict == Verdict::kHeld ? hi : lo) = mid;
  }
  const double mu_switch = 0.5 * (lo + hi);
  std::printf("[%s] switching mu %.4f (in [%.4f, %.4f]) against m g / (2 F) = %.4f: ratio %.3f\n", engine(),
              mu_switch, lo, hi, mu_star, mu_switch / mu_star);
  EXPECT_NEAR(mu_switch / mu_star, 1.0, 0.1);
}

// Well above the friction limit the pinch holds and creeps less than 0.1 mm/s.
TEST_P(AnalyticTest, HeldPinchCreepsBelowTenthMillimetrePerSecond) {
  const double force = 2.0;
  const double mu = 2.0 * kPinchMass * kG / (2.0 * force);
  const DynamicResult r = Pinch(mu, force);
  std::printf("[%s] creep of the pinch at mu = 2 m g / (2 F): %.4f mm/s, moved %.3f mm\n", engine(),
              r.slip_speed * 1e3, r.displacement * 1e3);
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  EXPECT_LT(r.slip_speed, 1e-4);
}

// A box resting in the palm (approach from below) needs no friction.
TEST_P(AnalyticTest, BoxInPalmHeldWithoutFriction) {
  const Vec3 size(PinchBox().x(), 0.04, 0.12);
  SceneFile scene = BoxScene(MakePadHand(2, true), size, 0.2, 0.0, GetParam());
  scene.options.quasistatic.tendon_force = TendonFor(1.0);
  GraspSimulator sim(scene.scene, scene.options);
  const Pose palm = PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 0, -0.5 * size.z()));
  const DynamicResult r = sim.Simulate(testing_dyn::PadPlacement(scene.scene, palm), SceneActuation(scene.scene, scene.options));
  std::printf("[%s] box in the palm at mu = 0: %s, %s\n", engine(), VerdictName(r.verdict), r.message.c_str());
  EXPECT_EQ(r.verdict, Verdict::kHeld) << r.message;
  ASSERT_FALSE(r.touching_links.empty());
  EXPECT_EQ(r.touching_links.front(), 0) << "the palm carries the box";
}

// The strict test (dynamics.hold_test directions) on that box: held against gravity, but with
// gravity along the hand's +approach (world +z here, away from the palm) the frictionless pads,
// touching vertical faces, push only horizontally, so nothing bears the 0.2 kg x g along z: the
// first direction tried drops it.
TEST_P(AnalyticTest, BoxInPalmFailsTheDirectionsTest) {
  const Vec3 size(PinchBox().x(), 0.04, 0.12);
  SceneFile scene = BoxScene(MakePadHand(2, true), size, 0.2, 0.0, GetParam());
  scene.options.quasistatic.tendon_force = TendonFor(1.0);
  scene.options.dynamics.hold_test = HoldTest::kDirections;
  GraspSimulator sim(scene.scene, scene.options);
  const Pose palm = PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, 0, -0.5 * size.z()));
  const DynamicResult r = sim.Simulate(testing_dyn::PadPlacement(scene.scene, palm), SceneActuation(scene.scene, scene.options));
  std::printf("[%s] box in the palm, directions: %s, %s (%d steps)\n", engine(), VerdictName(r.verdict),
              r.message.c_str(), r.steps);
  EXPECT_EQ(r.verdict, Verdict::kDropped) << r.message;
  EXPECT_EQ(r.hold_direction, "+approach");
  EXPECT_EQ(r.message.rfind("gravity along +approach: ", 0), 0u) << r.message;
  // The steps of both runs: each closes for 1000 steps; the second hold ends once 5 cm away.
  scene.options.dynamics.hold_test = HoldTest::kGravity;
  GraspSimulator plain(scene.scene, scene.options);
  const DynamicResult g = plain.Simulate(testing_dyn::PadPlacement(scene.scene, palm), SceneActuation(scene.scene, scene.options));
  EXPECT_EQ(g.verdict, Verdict::kHeld) << g.message;
  EXPECT_GT(r.steps, g.steps + 1000);
}

// One lever pushes a 1 kg box resting on the table (table friction 0.5: it does not slide);
// the pad is frictionless, so its force is normal, through the sphere centres, and is r alpha / L.
// (With friction on the pad, the tangential force the box's settling leaves is indeterminate,
// and it acts on the lever at the sphere's radius.)
TEST_P(AnalyticTest, FingerPushAppliesTorqueOverLever) {
  const SceneFile scene = BoxScene(MakePadHand(1, false), Vec3(0.06, 0.06, 0.06), 1.0, 0.0, GetParam());
  const DynamicsOptions options;
  const auto geometry = BuildSceneGeometry(scene.scene);
  internal::WorldFactory worlds(*geometry, options);
  // Hand x, z = world x, z; the pad's sphere centres at x = 0.03 + radius, z = 0.
  const Pose palm = PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(0.03 + kPadRadius - kJointX, 0, -kLever));
  auto world = worlds.Make(GetParam(), palm, VecX::Zero(1), /*with_table=*/true);
  world->SetGravity(kG);
  const double alpha = TendonFor(2.0), expected = kMomentArm * alpha / kLever;
  const int steps = static_cast<int>(std::lround(0.6 / scene.options.dynamics.timestep));
  const int average = static_cast<int>(std::lround(0.1 / scene.options.dynamics.timestep));
  Vec3 sum = Vec3::Zero();
  VecX q, qd;
  for (int s = 0; s < steps; ++s) {
    const double ramp = std::min(1.0, s * scene.options.dynamics.timestep / 0.2);
    world->JointState(&q, &qd);
    world->SetJointTorques(VecX::Constant(1, kMomentArm * alpha * ramp), VecX::Constant(1, 0.002));
    ASSERT_TRUE(world->Step());
    if (s >= steps - average) sum += world->HandForceOnObject();
  }
  const Vec3 force = sum / average;
  const Vec3 moved = world->ObjectBody().com;
  std::printf("[%s] finger push: force on the box (%.4f, %.4f, %.4f) N, r alpha / L = %.4f N (ratio %.4f); "
              "box moved %.3f mm, q %.4f rad\n",
              engine(), force.x(), force.y(), force.z(), expected, -force.x() / expected, moved.norm() * 1e3, q[0]);
  EXPECT_NEAR(-force.x() / expected, 1.0, 0.03);
  EXPECT_LT(moved.norm(), 1e-3) << "the table holds the box";
}

// Away from the hand, the object rests on the table, and once the table is taken away it falls
// with g: v = g t and z = g t^2 / 2 (to the integrator's one step).
TEST_P(AnalyticTest, FreeObjectFallsWithG) {
  const SceneFile scene = BoxScene(MakePadHand(2, true), Vec3(0.05, 0.05, 0.05), 0.3, 0.5, GetParam());
  const DynamicsOptions options;
  const auto geometry = BuildSceneGeometry(scene.scene);
  internal::WorldFactory worlds(*geometry, options);
  const Pose palm = PalmPose(Vec3::UnitZ(), Vec3::UnitX(), Vec3(1.0, 1.0, 1.0));
  auto world = worlds.Make(GetParam(), palm, VecX::Zero(2), /*with_table=*/true);
  world->SetGravity(kG);
  const double dt = scene.options.dynamics.timestep;
  const int steps = static_cast<int>(std::lround(0.2 / dt));
  const Vec3 on_table = world->ObjectBody().com;
  for (int s = 0; s < steps; ++s) {
    world->SetJointTorques(VecX::Zero(2), VecX::Zero(2));
    ASSERT_TRUE(world->Step());
  }
  const Vec3 start = world->ObjectBody().com;
  std::printf("[%s] on the table for %.2f s: moved %.4f mm\n", engine(), steps * dt, (start - on_table).norm() * 1e3);
  EXPECT_LT((start - on_table).norm(), 1e-4) << "the table carries the box";
  EXPECT_LT(world->ObjectBody().velocity.norm(), 1e-3);
  world->RemoveTable();
  const Vec3 v0 = world->ObjectBody().velocity;
  for (int s = 0; s < steps; ++s) {
    world->SetJointTorques(VecX::Zero(2), VecX::Zero(2));
    ASSERT_TRUE(world->Step());
  }
  const double t = steps * dt;
  const internal::BodyState b = world->ObjectBody();
  const double fall = start.z() - b.com.z();
  std::printf("[%s] free fall over %.2f s: v %.5f m/s (g t = %.5f), fall %.5f m (g t^2 / 2 = %.5f)\n", engine(), t,
              -b.velocity.z(), kG * t, fall, 0.5 * kG * t * t);
  EXPECT_NEAR(-(b.velocity.z() - v0.z()), kG * t, 1e-3 * kG * t);
  EXPECT_NEAR(fall + v0.z() * t, 0.5 * kG * t * t, 0.5 * kG * t * dt + 1e-5);
  EXPECT_NEAR(b.com.x(), start.x() + v0.x() * t, 1e-6);  // what the table left
  EXPECT_NEAR(b.com.y(), start.y() + v0.y() * t, 1e-6);
}

// Flat pads on a flat face: the SDM-like hand squeezes a 200 g, 60 mm cube (a mesh object)
// between its finger rows with gravity along the fingers' width, so only friction holds it; with
// about 20 N of grip from the 40 N tendon, Coulomb's capacity is the weight near mu = 0.1. Boxes
// against a mesh: one contact point per pair (MuJoCo without multiccd) lost this grasp up to
// mu = 0.3.
TEST_P(AnalyticTest, SidePinchOfACubeHoldsAboveItsFrictionLimit) {
  for (double mu : {0.04, 0.15, 0.3}) {
    SceneFile scene = testing_dyn::MakeBoxScene(testing_dyn::MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, mu);
    scene.options.dynamics.engine = GetParam();
    GraspSimulator sim(scene.scene, scene.options);
    const DynamicResult r = sim.Simulate(PalmPose(Vec3::UnitX(), Vec3::UnitY(), Vec3(-0.030, 0, 0)));
    std::printf("[%s] side pinch of the cube at mu %.2f: %s, %s\n", engine(), mu, VerdictName(r.verdict),
                r.message.c_str());
    EXPECT_EQ(r.verdict, mu < 0.1 ? Verdict::kDropped : Verdict::kHeld) << "mu " << mu << ": " << r.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, AnalyticTest,
                         ::testing::Values(DynamicsEngine::kBullet, DynamicsEngine::kMujoco),
                         [](const ::testing::TestParamInfo<DynamicsEngine>& info) {
                           return std::string(OptionToString(info.param));
                         });

}  // namespace
}  // namespace graspsim
