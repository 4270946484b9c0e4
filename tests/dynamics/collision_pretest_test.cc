// The box-hull and hull-hull separation pretests before Bullet's GJK
// (DynamicsOptions::separation_pretest): the bounds by hand, and runs with and without them that
// must agree bit for bit.
#include "dynamics/bullet/separation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/collision.h"
#include "core/scene.h"
#include "dynamics/dynamic_grasp.h"
#include "tests/core/test_util.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using internal::BoxHullCoresApart;
using internal::HullsCoresApart;
using internal::HullVertexBounds;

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
  EXPECT_NEAR(far_box.frame.getOrigin().x(), 0.030, 1e-15);
  EXPECT_NEAR(far_box.half.x(), 0.010, 1e-15);
  EXPECT_TRUE(BoxHullCoresApart(box, turned, *far, id, 0.003, &far_box));
  EXPECT_FALSE(BoxHullCoresApart(box, turned, *near, id, 0.003, &near_box));
  EXPECT_TRUE(BoxHullCoresApart(box, turned, *near, id, 0.0025, &near_box));
}

TEST(CollisionPretestTest, HullPairBoundsTheDistance) {
  const btTransform id = btTransform::getIdentity();
  const auto a = MakeCube(0.0, false);  // x in [0, 20] mm
  // Cube b at x0 = 23 mm: 3 mm apart along x, found by the vertex boxes' face axes.
  const auto b = MakeCube(0.023, false), c = MakeCube(0.021, false);
  EXPECT_TRUE(HullsCoresApart(*a, id, HullVertexBounds(*a), *b, id, HullVertexBounds(*b), 0.0029));
  EXPECT_FALSE(HullsCoresApart(*a, id, HullVertexBounds(*a), *b, id, HullVertexBounds(*b), 0.0031));
  EXPECT_FALSE(HullsCoresApart(*a, id, HullVertexBounds(*a), *c, id, HullVertexBounds(*c), 0.0029));
  EXPECT_FALSE(HullsCoresApart(*a, id, HullVertexBounds(*a), *a, id, HullVertexBounds(*a), 0.0));
  // Crossed edges: u, a 20 mm cube turned 45 deg about z, reaches x = 10 sqrt(2) mm with an edge
  // along z; w, the same cube turned 45 deg about z and then 90 deg about x, placed at x = D,
  // reaches back to x = D - 10 sqrt(2) mm with an edge along y. They are D - 20 sqrt(2) mm apart
  // along x = z cross y, an edge-edge axis; on every face axis their projections overlap (along
  // u's (1, 1, 0)/sqrt(2): w's centre at D/sqrt(2) = 21.4 mm, the two reaching 10 + 17.1 mm).
  auto centred = [] {
    auto hull = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < 8; ++i)
      hull->addPoint(btVector3((i & 1) ? 0.01 : -0.01, (i & 2) ? 0.01 : -0.01, (i & 4) ? 0.01 : -0.01), false);
    hull->recalcLocalAabb();
    hull->setMargin(0.0005);
    return hull;
  };
  const auto u = centred(), w = centred();
  const internal::HullBounds ub = HullVertexBounds(*u), wb = HullVertexBounds(*w);
  const btQuaternion turn(btVector3(0, 0, 1), M_PI / 4);
  const btTransform u_pose(turn, btVector3(0, 0, 0));
  for (double g : {0.001, 0.002}) {
    const btTransform w_pose(btQuaternion(btVector3(1, 0, 0), M_PI / 2) * turn, btVector3(0.02 * std::sqrt(2.0) + g, 0, 0));
    EXPECT_TRUE(HullsCoresApart(*u, u_pose, ub, *w, w_pose, wb, g - 1e-6)) << g;
    EXPECT_FALSE(HullsCoresApart(*u, u_pose, ub, *w, w_pose, wb, g + 1e-6)) << g;
    EXPECT_TRUE(HullsCoresApart(*w, w_pose, wb, *u, u_pose, ub, g - 1e-6)) << g;
  }
}

// A 40 x 10 x 2 mm slab turned 30 deg about z in its hull's frame: the hull frame's box is
// 39.6 x 28.7 x 2 mm, the fitted box the slab itself, from the principal axes and, with
// polyhedral features, from a face normal; the vertex box of an axis-aligned cube stays the cube.
TEST(CollisionPretestTest, VertexBoundsFitTurnedHulls) {
  for (bool features : {false, true}) {
    const btTransform turn(btQuaternion(btVector3(0, 0, 1), M_PI / 6), btVector3(0.005, 0, 0));
    btConvexHullShape slab;
    for (int i = 0; i < 8; ++i)
      slab.addPoint(turn(btVector3((i & 1) ? 0.02 : -0.02, (i & 2) ? 0.005 : -0.005, (i & 4) ? 0.001 : -0.001)), false);
    slab.recalcLocalAabb();
    if (features) slab.initializePolyhedralFeatures();
    const internal::HullBounds b = HullVertexBounds(slab);
    btVector3 half = b.half;
    std::sort(&half[0], &half[0] + 3);
    EXPECT_NEAR(half[0], 0.001, 1e-9) << features;
    EXPECT_NEAR(half[1], 0.005, 1e-9) << features;
    EXPECT_NEAR(half[2], 0.020, 1e-9) << features;
    EXPECT_NEAR((b.frame.getOrigin() - btVector3(0.005, 0, 0)).length(), 0.0, 1e-9) << features;
    // Every vertex inside the box.
    for (int i = 0; i < slab.getNumPoints(); ++i) {
      const btVector3 v = b.frame.inverse()(slab.getUnscaledPoints()[i]);
      for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(v[k]), b.half[k] + 1e-12);
    }
  }
  const internal::HullBounds cube = HullVertexBounds(*MakeCube(0.0, true));
  EXPECT_EQ(cube.frame.getBasis(), btMatrix3x3::getIdentity());
  EXPECT_NEAR(cube.half.x(), 0.01, 1e-15);
}

// Runs of `scene`'s candidates `ids` with and without the pretest on `engine`:
// the same verdicts, steps and, bit for bit, final poses, joint angles and penetration.
void ExpectSameRuns(const SceneFile& scene, DynamicsEngine engine, const std::vector<int>& ids, int min_touched) {
  const std::vector<Candidate> candidates = GenerateCandidates(scene.scene, scene.options.planner);
  RunOptions with = scene.options, without = scene.options;
  with.dynamics.engine = without.dynamics.engine = engine;
  with.dynamics.separation_pretest = true;
  without.dynamics.separation_pretest = false;
  GraspSimulator sim_with(scene.scene, with), sim_without(scene.scene, without);
  CollisionWorld collision(scene.scene);
  int touched = 0;
  for (int c : ids) {
    ASSERT_LT(static_cast<size_t>(c), candidates.size());
    const DynamicResult a = sim_with.SimulateCandidate(candidates[c], &collision);
    const DynamicResult b = sim_without.SimulateCandidate(candidates[c], &collision);
    EXPECT_EQ(a.verdict, b.verdict) << c;
    EXPECT_EQ(a.steps, b.steps) << c;
    if (a.verdict == DynamicResult::Verdict::kNoContact) continue;
    touched += a.max_penetration > 0.0;
    EXPECT_EQ(a.touching_links, b.touching_links) << c;
    EXPECT_EQ((a.final_object_in_palm.matrix() - b.final_object_in_palm.matrix()).cwiseAbs().maxCoeff(), 0.0) << c;
    EXPECT_EQ((a.final_q - b.final_q).cwiseAbs().maxCoeff(), 0.0) << c;
    EXPECT_EQ(a.max_penetration, b.max_penetration) << c;
  }
  EXPECT_GE(touched, min_touched);
}

SceneFile ShortenedIfSanitized(SceneFile scene) {
  if (testing_dyn::Sanitized()) {
    scene.options.dynamics.close_time = 0.2;
    scene.options.dynamics.hold_time = 0.1;
  }
  return scene;
}

// The pretest skips only narrow-phase calls that cannot report a contact, so the runs are
// identical (mug candidates 16, held, and 248, dropped, both with the boxes of the fingers
// around the mug's convex parts): on Bullet (box-hull pairs) and on MuJoCo (box-mesh pairs).
TEST(CollisionPretestTest, RunsAreTheSameBitForBit) {
  const SceneFile scene = ShortenedIfSanitized(LoadSceneFile(std::string(GRASPSIM_SOURCE_DIR) + "/scenes/mug.yaml"));
  ExpectSameRuns(scene, DynamicsEngine::kBullet, {16, 248}, 2);
  ExpectSameRuns(scene, DynamicsEngine::kMujoco, {16, 248}, 2);
}

// The same with hull-hull pairs (mesh-mesh on MuJoCo): the GraspIt!-format test hand's mesh links
// (one hull each) around the mug's convex parts, the first six candidates.
TEST(CollisionPretestTest, HullPairRunsAreTheSameBitForBit) {
  test::TempDir dir;
  const std::string path = dir.Write(
      "scene.yaml", "name: hulls\nhand: " + test::SourcePath("tests/data/graspit/two_finger.yaml") +
                        "\nobject: {mesh: " + test::SourcePath("scenes/objects/mug.obj") +
                        ", mass: 0.2}\nplanner: {spacing: 0.03, rolls_deg: [0], faces: [+x, -y]}\n");
  const SceneFile scene = ShortenedIfSanitized(LoadSceneFile(path));
  ExpectSameRuns(scene, DynamicsEngine::kBullet, {0, 1, 2, 3, 4, 5}, 3);
  ExpectSameRuns(scene, DynamicsEngine::kMujoco, {0, 1, 2, 3, 4, 5}, 3);
}

}  // namespace
}  // namespace graspsim
