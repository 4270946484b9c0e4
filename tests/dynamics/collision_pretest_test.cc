// The box-hull separation pretest before Bullet's GJK (DynamicsOptions::separation_pretest):
// the bound by hand, and runs with and without it that must agree bit for bit.
#include "dynamics/bullet/bullet_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using internal::BoxHullCoresApart;

// A 20 mm box (margin 0.5 mm: core half extents 9.5 mm) at the origin, and a 20 mm cube hull
// with x in [x0, x0 + 0.02], y and z in [-0.01, 0.01].
btBoxShape MakeBox() {
  btBoxShape box(btVector3(0.01, 0.01, 0.01));
  box.setMargin(0.0005);
  return box;
}
std::unique_ptr<btConvexHullShape> MakeCube(double x0, bool features) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < 8; ++i)
    hull->addPoint(btVector3(x0 + ((i & 1) ? 0.02 : 0.0), (i & 2) ? 0.01 : -0.01, (i & 4) ? 0.01 : -0.01), false);
  hull->recalcLocalAabb();
  hull->setMargin(0.0005);
  if (features) hull->initializePolyhedralFeatures();
  return hull;
}

TEST(CollisionPretestTest, BoxAxisBoundsTheDistance) {
  const btBoxShape box = MakeBox();
  const btTransform id = btTransform::getIdentity();
  // Along x the cores are x0 - 9.5 mm apart: 2.5 mm at x0 = 12 mm, 3.5 mm at 13 mm; gap 3 mm.
  EXPECT_FALSE(BoxHullCoresApart(box, id, *MakeCube(0.012, false), id, 0.003));
  EXPECT_TRUE(BoxHullCoresApart(box, id, *MakeCube(0.013, false), id, 0.003));
  // The cube at x0 = 0 moved by -52 mm: x in [-52, -32] mm, 32 - 9.5 = 22.5 mm apart along -x.
  const btTransform left(btQuaternion::getIdentity(), btVector3(-0.052, 0, 0));
  EXPECT_TRUE(BoxHullCoresApart(box, id, *MakeCube(0.0, false), left, 0.003));
  // Overlapping shapes are never apart.
  EXPECT_FALSE(BoxHullCoresApart(box, id, *MakeCube(0.0, true), id, 0.0));
}

TEST(CollisionPretestTest, HullFaceNormalBoundsTheDistance) {
  // The box turned 45 deg about z reaches 9.5 mm x sqrt(2) = 13.435 mm along x. Cube at x0 = 20 mm:
  // its -x face is 20 - 13.435 = 6.565 mm from the box core (> 3 mm), but on the box's own axes
  // the projections overlap: along (1, 1)/sqrt(2) the cube starts at (20 - 10)/sqrt(2) = 7.07 mm
  // < 9.5 mm, along (-1, 1)/sqrt(2) it ends at (-20 + 10)/sqrt(2) = -7.07 mm > -9.5 mm, and z
  // overlaps. So only the hull's face normal (polyhedral features) separates them.
  const btBoxShape box = MakeBox();
  const btTransform turned(btQuaternion(btVector3(0, 0, 1), M_PI / 4), btVector3(0, 0, 0));
  const btTransform id = btTransform::getIdentity();
  EXPECT_FALSE(BoxHullCoresApart(box, turned, *MakeCube(0.020, false), id, 0.003));
  EXPECT_TRUE(BoxHullCoresApart(box, turned, *MakeCube(0.020, true), id, 0.003));
  // At x0 = 16 mm the face is 16 - 13.435 = 2.565 mm away: within the gap.
  EXPECT_FALSE(BoxHullCoresApart(box, turned, *MakeCube(0.016, true), id, 0.003));
  // The cube's vertex box is the cube (centre x0 + 10 mm, half extents 10 mm): along its x axis
  // the same 6.565 and 2.565 mm, without polyhedral features.
  const auto far = MakeCube(0.020, false), near = MakeCube(0.016, false);
  const internal::HullBounds far_box = internal::HullVertexBounds(*far), near_box = internal::HullVertexBounds(*near);
  EXPECT_NEAR(far_box.center.x(), 0.030, 1e-15);
  EXPECT_NEAR(far_box.half.x(), 0.010, 1e-15);
  EXPECT_TRUE(BoxHullCoresApart(box, turned, *far, id, 0.003, &far_box));
  EXPECT_FALSE(BoxHullCoresApart(box, turned, *near, id, 0.003, &near_box));
  EXPECT_TRUE(BoxHullCoresApart(box, turned, *near, id, 0.0025, &near_box));
}

// The pretest skips only GJK calls that cannot report a contact, so the runs are identical: the
// same steps and, bit for bit, the same final object pose and joint angles (mug candidates 16,
// held, and 248, dropped, both with the boxes of the fingers around the mug's convex parts).
TEST(CollisionPretestTest, RunsAreTheSameBitForBit) {
  SceneFile scene = LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml");
  if (testing_dyn::Sanitized()) {
    scene.options.dynamics.close_time = 0.2;
    scene.options.dynamics.hold_time = 0.1;
  }
  const std::vector<Candidate> candidates = GenerateCandidates(scene.scene, scene.options.planner);
  ASSERT_GT(candidates.size(), 248u);
  RunOptions with = scene.options, without = scene.options;
  with.dynamics.separation_pretest = true;
  without.dynamics.separation_pretest = false;
  GraspSimulator sim_with(scene.scene, with), sim_without(scene.scene, without);
  CollisionWorld collision(scene.scene);
  for (int c : {16, 248}) {
    const DynamicResult a = sim_with.SimulateCandidate(candidates[c], &collision);
    const DynamicResult b = sim_without.SimulateCandidate(candidates[c], &collision);
    EXPECT_EQ(a.verdict, b.verdict) << c;
    EXPECT_EQ(a.steps, b.steps) << c;
    EXPECT_GT(a.links_touching, 0) << c;
    EXPECT_EQ(a.touching_links, b.touching_links) << c;
    EXPECT_EQ((a.final_object_in_palm.matrix() - b.final_object_in_palm.matrix()).cwiseAbs().maxCoeff(), 0.0) << c;
    EXPECT_EQ((a.final_q - b.final_q).cwiseAbs().maxCoeff(), 0.0) << c;
    EXPECT_EQ(a.max_penetration, b.max_penetration) << c;
  }
}

}  // namespace
}  // namespace graspsim
