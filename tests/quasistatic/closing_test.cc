// Algorithm 1 on hands whose answers can be worked out by hand: a one-joint finger closing on a
// wall stops where geometry says, and GraspIt!'s blocking rule holds for a two-joint finger.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"
#include "tests/quasistatic/finger_scene.h"

namespace graspsim {
namespace {

using test::FingerScene;

TEST(ClosingTest, OneJointFingerStopsWhereTheWallIs) {
  // Wall x = -0.05. The link's inner tip corner (-0.005, 0, 0.1) in the link frame reaches
  // x = -0.005 cos t - 0.1 sin t, so contact at 0.005 cos t + 0.1 sin t = 0.05:
  // t = asin(0.05 / R) - atan2(0.005, 0.1), R = |(0.005, 0.1)|.
  const SceneFile scene = FingerScene(false, Vec3(-0.15, -0.05, -0.05), Vec3(-0.05, 0.05, 0.2), 10.0);
  const double R = std::hypot(0.005, 0.1);
  const double t_contact = std::asin(0.05 / R) - std::atan2(0.005, 0.1);
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_GE(r.events.size(), 2u) << r.message;
  // Contact tolerance 0.1 mm at a 0.1 m lever: within 1e-3 rad, i.e. 0.01 N of tendon force.
  EXPECT_NEAR(r.final_q[0], t_contact, 1.5e-3);
  EXPECT_EQ(r.events[0].stage, QsStage::kClosing);
  EXPECT_NEAR(r.events[0].alpha, t_contact / 0.1, 1.5e-2);
  // At the moment of contact the tendon and the spring balance: nothing to push with.
  EXPECT_LT(r.events[0].unbalanced_force, 1e-4);
  // Finally alpha = 10 N: joint torque 0.1 - 0.1 t_contact must be carried by the contact,
  // so the force lies between tau / R (force perpendicular to the lever) and tau / (R cos 45).
  const double tau = 0.010 * 10.0 - 0.1 * t_contact;
  EXPECT_EQ(r.events.back().stage, QsStage::kFinal);
  EXPECT_GE(r.final_unbalanced_force, tau / R * (1 - 1e-3));
  EXPECT_LE(r.final_unbalanced_force, tau / (R * std::cos(kPi / 4)) * (1 + 1e-3));
  // One link touching: a push, not a grasp.
  EXPECT_EQ(r.outcome, QsOutcome::kTooFewContacts);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_TRUE(r.contacts[0].normal.isApprox(Vec3(-1, 0, 0), 1e-6));
}

TEST(ClosingTest, ContactOnTheProximalLinkLeavesTheDistalJointFree) {
  // A low block whose corner (x, z) = (-0.02, 0.04) meets the proximal inner face
  // {p : p . (cos t, sin t) = -0.005} at -0.02 cos t + 0.04 sin t = -0.005.
  const SceneFile scene = FingerScene(true, Vec3(-0.1, -0.05, -0.05), Vec3(-0.02, 0.05, 0.04), 8.0);
  const double R = std::hypot(0.02, 0.04);
  const double t_contact = std::atan2(0.02, 0.04) + std::asin(-0.005 / R);
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_FALSE(r.events.empty()) << r.message;
  // Stopping within the contact tolerance (0.1 mm) at a 44 mm lever: within 2.3e-3 rad.
  EXPECT_NEAR(r.final_q[0], t_contact, 2.5e-3);
  ASSERT_EQ(r.events[0].new_links.size(), 1u);
  EXPECT_EQ(scene.scene.hand.links[r.events[0].new_links[0]].name, "proximal");
  // The distal joint is not blocked: it ends at its free angle at 8 N, 0.1 rad/N * 8 = 0.8 rad.
  EXPECT_NEAR(r.final_q[1], 0.8, 1e-9);
}

TEST(ClosingTest, ContactOnTheDistalLinkBlocksTheWholeFinger) {
  // A wall at x = -0.08 that only the distal link reaches: both joints freeze at the contact.
  const SceneFile scene = FingerScene(true, Vec3(-0.2, -0.05, -0.05), Vec3(-0.08, 0.05, 0.3), 8.0);
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_FALSE(r.events.empty()) << r.message;
  ASSERT_EQ(r.events[0].new_links.size(), 1u);
  EXPECT_EQ(scene.scene.hand.links[r.events[0].new_links[0]].name, "distal");
  const double alpha_contact = r.events[0].alpha;
  EXPECT_LT(alpha_contact, 8.0);
  // Both joints stayed where they were at the contact (free angles at alpha_contact).
  EXPECT_NEAR(r.final_q[0], 0.1 * alpha_contact, 1e-9);
  EXPECT_NEAR(r.final_q[1], std::min(1.0, 0.1 * alpha_contact), 1e-9);
  // And the tip really is on the wall: x of the distal's inner tip corner = -0.08.
  const double t1 = r.final_q[0], t2 = r.final_q[0] + r.final_q[1];
  const double tip_x = -0.1 * std::sin(t1) - 0.05 * std::sin(t2) - 0.005 * std::cos(t2);
  EXPECT_NEAR(tip_x, -0.08, 1.5e-4) << "alpha " << alpha_contact << " q " << r.final_q.transpose() << " contact "
                                   << r.contacts[0].point.transpose();
}

TEST(ClosingTest, NoObjectInReachLeavesTheFingerFree) {
  const SceneFile scene = FingerScene(true, Vec3(1.0, 1.0, 1.0), Vec3(1.1, 1.1, 1.1), 8.0);
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  EXPECT_NEAR(r.final_q[0], 0.8, 1e-9);
  EXPECT_NEAR(r.final_q[1], 0.8, 1e-9);
  EXPECT_EQ(r.outcome, QsOutcome::kTooFewContacts);
}

// A thick-walled cup as one closed surface (revolved in 64 segments): outer radius R, inner r,
// height h, bottom b, its axis at (cx, 0) and its bottom at z0.
MeshPart CupSurface(double R, double r, double h, double b, double cx, double z0) {
  const int n = 64;
  const std::vector<std::array<double, 2>> profile = {{0, 0}, {R, 0}, {R, h}, {r, h}, {r, b}, {0, b}};
  MeshPart part;
  std::vector<std::vector<int>> ring(profile.size());
  for (size_t i = 0; i < profile.size(); ++i)
    for (int k = 0; k < (profile[i][0] == 0.0 ? 1 : n); ++k) {
      const double a = 2.0 * kPi * k / n;
      ring[i].push_back(static_cast<int>(part.vertices.size()));
      part.vertices.emplace_back(cx + profile[i][0] * std::cos(a), profile[i][0] * std::sin(a), z0 + profile[i][1]);
    }
  auto at = [&](size_t i, int k) { return ring[i].size() == 1 ? ring[i][0] : ring[i][k % n]; };
  for (size_t i = 0; i + 1 < profile.size(); ++i)
    for (int k = 0; k < n; ++k) {
      const int a = at(i, k), bq = at(i, k + 1), c = at(i + 1, k + 1), d = at(i + 1, k);
      if (a != bq) part.triangles.emplace_back(a, bq, c);
      if (c != d) part.triangles.emplace_back(a, c, d);
    }
  return part;
}

TEST(ClosingTest, AFingerInACupTouchesItsInnerWall) {
  // The one-joint finger stands in the cavity of a cup given as one surface (inner radius 50 mm,
  // axis at x = 20 mm): flexing toward -x, its tip meets the inner wall near x = -30 mm, inside
  // the cup's convex hull (radius 60 mm), where a hull would have stopped nothing: the finger
  // starts inside the hull.
  SceneFile scene = FingerScene(false, Vec3(-0.15, -0.05, -0.05), Vec3(-0.05, 0.05, 0.2), 10.0);
  Mesh mesh;
  mesh.parts.push_back(CupSurface(0.06, 0.05, 0.16, 0.01, 0.02, -0.04));
  SceneObject& obj = scene.scene.object;
  obj.mesh = mesh;
  obj.mass_properties = ComputeMassProperties(mesh, 0.2, "cup");
  obj.bbox = ComputeBoundingBox(mesh);
  obj.rho = MaxVertexDistance(mesh, obj.mass_properties.com);
  obj.convex_parts = false;
  obj.surface = mesh.parts[0];
  QsWorkspace ws(scene.scene);
  const QsResult r = Analyze(scene.scene, scene.options.quasistatic, PlacementAt(scene.scene, Pose::Identity()), SceneActuation(scene.scene, scene.options), &ws);
  ASSERT_FALSE(r.contacts.empty()) << r.message;
  // Where the circle would be met: the tip's corners (x -0.005, y +-0.005, z 0.1 in the link)
  // meet the inner circle at x = 0.02 - sqrt(0.05^2 - 0.005^2) = -0.02975 when
  // 0.005 cos t + 0.1 sin t = 0.02975.
  const double R = std::hypot(0.005, 0.1);
  const double wall = 0.02 - std::sqrt(0.05 * 0.05 - 0.005 * 0.005);
  const double t_circle = std::asin(-wall / R) - std::atan2(0.005, 0.1);
  for (const QsContact& c : r.contacts) {
    EXPECT_EQ(c.link_name, "proximal");
    const double radius = std::hypot(c.point.x() - 0.02, c.point.y());
    EXPECT_GT(radius, 0.05 * std::cos(kPi / 64) - 1e-6);  // on the inner wall (a 64-gon)
    EXPECT_LT(radius, 0.05 + 1e-6);
    EXPECT_LT(radius, 0.06 - 0.005);                      // strictly inside the convex hull
    EXPECT_LT(c.normal.x(), -0.98);                      // the finger pushes the wall outward (-x)
  }
  // The joint stopped near the circle's angle (the 64-gon's flats lie up to 0.06 mm inside it).
  EXPECT_NEAR(r.final_q[0], t_circle, 0.002);
}

}  // namespace
}  // namespace graspsim
