// Distances and normals between hand links and objects against analytic values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision.h"
#include "core/scene.h"

namespace graspsim {
namespace {

// A "hand" with no joints: just a palm carrying one shape.
Scene OneShapeScene(const Shape& shape) {
  Scene scene;
  Link palm;
  palm.name = "palm";
  palm.shapes.push_back(shape);
  scene.hand.links.push_back(palm);
  Mesh cube;
  cube.parts.push_back(MakeBoxPart(Vec3(0.05, 0.05, 0.05)));  // half extent 0.025
  scene.object = MakeSceneObject(cube, 0.1, "cube");
  return scene;
}

Shape BoxShape(const Vec3& size) {
  Shape s;
  s.type = Shape::Type::kBox;
  s.box_size = size;
  return s;
}

Shape SphereShape(double r) {
  Shape s;
  s.type = Shape::Type::kSphere;
  s.radius = r;
  return s;
}

Pose At(const Vec3& t, double yaw = 0.0) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  p.translation() = t;
  return p;
}

TEST(CollisionTest, BoxAboveBoxFaceToFace) {
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.1, 0.1, 0.02)));
  CollisionWorld world(scene);
  for (double yaw : {0.0, 0.3, kPi / 4}) {
    // Gap = 0.1 - 0.01 (half slab) - 0.025 (half cube); the yaw does not change it.
    world.SetHandState(At(Vec3(0.003, -0.002, 0.1), yaw), VecX());
    ContactPoint cp;
    EXPECT_NEAR(world.LinkDistance(0, &cp), 0.065, 1e-7) << yaw;
    EXPECT_TRUE(cp.normal.isApprox(Vec3(0, 0, -1), 1e-6)) << cp.normal.transpose();
    EXPECT_NEAR(cp.point.z(), 0.025, 1e-7);
    EXPECT_NEAR(cp.link_point.z(), 0.09, 1e-7);
  }
}

TEST(CollisionTest, BoxEdgeToBoxEdge) {
  // A 0.02 cube turned 45 deg about z, beside the object cube along x: its edge reaches
  // 0.01*sqrt(2) toward the object, so the gap is 0.1 - 0.025 - 0.01 sqrt(2).
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.02, 0.02)));
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.1, 0.0, 0.0), kPi / 4), VecX());
  ContactPoint cp;
  EXPECT_NEAR(world.LinkDistance(0, &cp), 0.075 - 0.01 * std::sqrt(2.0), 1e-7);
  EXPECT_TRUE(cp.normal.isApprox(Vec3(-1, 0, 0), 1e-6));
}

TEST(CollisionTest, BoxPenetration) {
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.02, 0.02)));
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.0, 0.0, 0.03)), VecX());  // bottom at 0.02: 5 mm into the cube
  ContactPoint cp;
  EXPECT_NEAR(world.LinkDistance(0, &cp), -0.005, 1e-6);
  EXPECT_TRUE(cp.normal.isApprox(Vec3(0, 0, -1), 1e-5));
}

TEST(CollisionTest, SphereToBoxFaceEdgeAndPenetration) {
  const Scene scene = OneShapeScene(SphereShape(0.01));
  CollisionWorld world(scene);
  ContactPoint cp;
  // Facing the +x face.
  world.SetHandState(At(Vec3(0.06, 0.01, -0.005)), VecX());
  EXPECT_NEAR(world.LinkDistance(0, &cp), 0.06 - 0.025 - 0.01, 1e-7);
  EXPECT_TRUE(cp.normal.isApprox(Vec3(-1, 0, 0), 1e-6));
  EXPECT_TRUE(cp.point.isApprox(Vec3(0.025, 0.01, -0.005), 1e-6));
  // Facing the edge x = y = 0.025: the closest point is on the edge.
  world.SetHandState(At(Vec3(0.1, 0.05, 0.0)), VecX());
  const Vec3 d(0.075, 0.025, 0.0);
  EXPECT_NEAR(world.LinkDistance(0, &cp), d.norm() - 0.01, 1e-7);
  EXPECT_TRUE(cp.normal.isApprox(-d.normalized(), 1e-6));
  EXPECT_TRUE(cp.point.isApprox(Vec3(0.025, 0.025, 0.0), 1e-6));
  // 5 mm into the +z face.
  world.SetHandState(At(Vec3(0.0, 0.0, 0.03)), VecX());
  EXPECT_NEAR(world.LinkDistance(0, &cp), -0.005, 1e-6);
  EXPECT_TRUE(cp.normal.isApprox(Vec3(0, 0, -1), 1e-5));
}

TEST(CollisionTest, ContactsWithinTolerance) {
  const Scene scene = OneShapeScene(SphereShape(0.01));
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.0, 0.0, 0.03505)), VecX());
  EXPECT_TRUE(world.LinkContacts(0, 1e-5).empty());
  const std::vector<ContactPoint> contacts = world.LinkContacts(0, 1e-4);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].distance, 5e-5, 1e-8);
}

}  // namespace
}  // namespace graspsim
