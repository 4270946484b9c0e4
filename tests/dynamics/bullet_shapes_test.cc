// The Bullet adapter's shapes: built once per scene and shape setting, kept with the scene's
// geometry, and carrying DynamicsOptions' margin and contact clipping.
#include "dynamics/bullet/bullet_shapes.h"

#include <gtest/gtest.h>

#include "core/scene.h"
#include "dynamics/dynamics_options.h"
#include "tests/dynamics/test_hand.h"

namespace graspsim {
namespace {

using internal::BulletShapes;
using testing_dyn::MakeBoxScene;
using testing_dyn::MakeSdmHand;

TEST(BulletShapesTest, OnePerSettingShared) {
  const Scene scene = MakeBoxScene(MakeSdmHand(), Vec3(0.06, 0.06, 0.06), 0.2, 1.0).scene;
  const auto geometry = BuildSceneGeometry(scene);
  DynamicsOptions options;
  const BulletShapes& a = BulletShapes::Of(*geometry, options);
  EXPECT_EQ(&BulletShapes::Of(*geometry, options), &a);
  EXPECT_EQ(a.margin(), 0.0005);
  ASSERT_NE(a.object_body().shape, nullptr);
  EXPECT_EQ(a.object_body().shape->getShapeType(), CONVEX_HULL_SHAPE_PROXYTYPE);  // one part: no compound
  const auto* hull = static_cast<const btConvexHullShape*>(a.object_body().shape);
  EXPECT_EQ(hull->getMargin(), 0.0005);
  EXPECT_NE(hull->getConvexPolyhedron(), nullptr);
  EXPECT_TRUE(a.object_body().frame.pose.isApprox(geometry->object_frame().pose));
  for (int l = 0; l < scene.hand.NumLinks(); ++l)
    EXPECT_TRUE(a.link_body(l).frame.pose.isApprox(geometry->link_frame(l).pose)) << l;

  options.dynamics_margin = 0.001;
  options.polyhedral_contacts = false;
  const BulletShapes& b = BulletShapes::Of(*geometry, options);
  EXPECT_NE(&b, &a);
  const auto* gjk = static_cast<const btConvexHullShape*>(b.object_body().shape);
  EXPECT_EQ(gjk->getMargin(), 0.001);
  EXPECT_EQ(gjk->getConvexPolyhedron(), nullptr);
  EXPECT_EQ(&BulletShapes::Of(*geometry, options), &b);
}

}  // namespace
}  // namespace graspsim
