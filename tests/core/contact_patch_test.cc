// Contact patches of convex-part objects (CollisionWorld::LinkContacts with patches): the corners
// of the overlap polygon of a face on a face, the two ends of a line contact, one point at a
// vertex; every coordinate below is worked out by hand from the shapes' sizes and poses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/collision.h"
#include "core/scene.h"

namespace graspsim {
namespace {

constexpr double kTol = 1e-4;   // the contact tolerance
constexpr double kGap = 5e-5;   // the placement's gap: half the tolerance
constexpr double kHalf = 0.025; // half extent of the object cube

// A "hand" with no joints: a palm carrying one shape, over `part`.
Scene OneShapeScene(const Shape& shape, const MeshPart& part) {
  Scene scene;
  Link palm;
  palm.name = "palm";
  palm.shapes.push_back(shape);
  scene.hand.links.push_back(palm);
  Mesh mesh;
  mesh.parts.push_back(part);
  scene.object = MakeSceneObject(mesh, 0.1, "object");
  return scene;
}

MeshPart Cube() { return MakeBoxPart(Vec3(2 * kHalf, 2 * kHalf, 2 * kHalf)); }

Shape BoxShape(const Vec3& size) {
  Shape s;
  s.type = Shape::Type::kBox;
  s.box_size = size;
  return s;
}

Pose At(const Vec3& t, const Mat3& r = Mat3::Identity()) {
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = t;
  return p;
}

Mat3 Yaw(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

// Whether `points` are exactly `expected` in some order (each to 1e-7 m).
void ExpectSamePoints(const std::vector<ContactPoint>& points, std::vector<Vec3> expected) {
  ASSERT_EQ(points.size(), expected.size());
  for (const ContactPoint& cp : points) {
    auto it = std::find_if(expected.begin(), expected.end(), [&](const Vec3& e) { return (e - cp.point).norm() < 1e-7; });
    ASSERT_TRUE(it != expected.end()) << "unexpected patch point " << cp.point.transpose();
    expected.erase(it);
  }
}

TEST(ContactPatchTest, AFaceOnAFaceOverhangingAnEdgeIsTheOverlapRectangle) {
  // A 20 x 30 x 10 mm pad centred at x = 20 mm over the cube's top face (x <= 25 mm): the overlap
  // is x in [10, 25] mm, y in [-15, 15] mm, on the face z = 25 mm.
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.03, 0.01)), Cube());
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.02, 0.0, kHalf + 0.005 + kGap)), VecX());
  const std::vector<ContactPoint> off = world.LinkContacts(0, kTol);
  ASSERT_EQ(off.size(), 1u);  // without patches: the closest pair alone
  const std::vector<ContactPoint> on = world.LinkContacts(0, kTol, true);
  ExpectSamePoints(on, {Vec3(0.01, -0.015, kHalf), Vec3(0.01, 0.015, kHalf), Vec3(0.025, -0.015, kHalf),
                        Vec3(0.025, 0.015, kHalf)});
  for (const ContactPoint& cp : on) {
    EXPECT_TRUE(cp.normal.isApprox(Vec3(0, 0, -1), 1e-6)) << cp.normal.transpose();  // the face's
    EXPECT_NEAR(cp.link_point.z(), kHalf + kGap, 1e-7);                             // on the pad
    EXPECT_NEAR(cp.distance, kGap, 1e-7);
    EXPECT_EQ(cp.link, 0);
    EXPECT_EQ(cp.part, 0);
  }
}

TEST(ContactPatchTest, ATurnedPlateOnAFaceIsTheOctagonOfTheOverlap) {
  // A 60 x 60 mm plate turned 45 deg about z, centred over the 50 x 50 mm top face: the plate is
  // |x| + |y| <= 30 sqrt(2) mm = 42.43 mm, which cuts every corner of the face: an octagon with two
  // corners on each edge of the face, at 42.43 - 25 = 17.43 mm from its middle.
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.06, 0.06, 0.01)), Cube());
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.0, 0.0, kHalf + 0.005 + kGap), Yaw(kPi / 4)), VecX());
  const double c = 0.03 * std::sqrt(2.0) - kHalf;
  std::vector<Vec3> octagon;
  for (double s : {-1.0, 1.0})
    for (double t : {-c, c}) {
      octagon.emplace_back(s * kHalf, t, kHalf);
      octagon.emplace_back(t, s * kHalf, kHalf);
    }
  ExpectSamePoints(world.LinkContacts(0, kTol, true), octagon);
  // A 20 x 20 mm pad turned 45 deg lies inside the face: its own four corners, 14.14 mm from the middle.
  const Scene small = OneShapeScene(BoxShape(Vec3(0.02, 0.02, 0.01)), Cube());
  CollisionWorld small_world(small);
  small_world.SetHandState(At(Vec3(0.0, 0.0, kHalf + 0.005 + kGap), Yaw(kPi / 4)), VecX());
  const double r = 0.01 * std::sqrt(2.0);
  ExpectSamePoints(small_world.LinkContacts(0, kTol, true),
                   {Vec3(r, 0, kHalf), Vec3(-r, 0, kHalf), Vec3(0, r, kHalf), Vec3(0, -r, kHalf)});
}

TEST(ContactPatchTest, ATiltedPadTouchesAlongItsLowEdgeOnly) {
  // The pad of the first test tilted 1 deg about y, its low edge (x = -10 mm in its own frame) at
  // the gap above x = 0: the far edge is 20 mm sin(1 deg) = 0.35 mm higher, beyond the tolerance,
  // so the patch is the low edge's two ends, y = -15 and 15 mm.
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.03, 0.01)), Cube());
  CollisionWorld world(scene);
  const double a = Deg2Rad(1.0);
  const Mat3 tilt = Eigen::AngleAxisd(-a, Vec3::UnitY()).toRotationMatrix();  // +x end rises
  // The low edge (box frame x = -0.01, z = -0.005) at height kHalf + kGap, x = 0.
  const Vec3 low = tilt * Vec3(-0.01, 0.0, -0.005);
  world.SetHandState(At(Vec3(-low.x(), 0.0, kHalf + kGap - low.z()), tilt), VecX());
  ExpectSamePoints(world.LinkContacts(0, kTol, true), {Vec3(0.0, -0.015, kHalf), Vec3(0.0, 0.015, kHalf)});
}

TEST(ContactPatchTest, ABoxEdgeOnACylinderSideIsTheLinesTwoEnds) {
  // A 10 x 10 x 40 mm bar turned 45 deg about its long axis, parallel to the axis of a 32-sided
  // cylinder of radius 30 mm and length 100 mm: its edge touches the side along a line 40 mm long.
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.01, 0.01, 0.04)), MakeCylinderPart(0.03, 0.1, 32));
  CollisionWorld world(scene);
  const double half_diagonal = 0.005 * std::sqrt(2.0);
  // On a vertex line of the prism (angle 0, x = 30 mm): edge on edge.
  world.SetHandState(At(Vec3(0.03 + kGap + half_diagonal, 0.0, 0.01), Yaw(kPi / 4)), VecX());
  EXPECT_EQ(world.LinkContacts(0, kTol).size(), 1u);
  ExpectSamePoints(world.LinkContacts(0, kTol, true), {Vec3(0.03, 0.0, -0.01), Vec3(0.03, 0.0, 0.03)});
  // Facing the middle of a side face (angle pi/32, at distance 30 cos(pi/32) mm from the axis).
  const double b = kPi / 32, d = 0.03 * std::cos(b);
  const Vec3 dir(std::cos(b), std::sin(b), 0.0);
  world.SetHandState(At((d + kGap + half_diagonal) * dir + Vec3(0, 0, 0.01), Yaw(kPi / 4 + b)), VecX());
  ExpectSamePoints(world.LinkContacts(0, kTol, true), {d * dir + Vec3(0, 0, -0.01), d * dir + Vec3(0, 0, 0.03)});
}

TEST(ContactPatchTest, ACylinderSideOnAFaceIsTheLinesTwoEnds) {
  // A link cylinder (radius 5 mm, length 30 mm) lying along x on the top face: the line y = 0,
  // x in [-15, 15] mm. Turned pi/16 about its axis, its nearest rim sample points (every pi/8) are
  // 5 mm (1 - cos(pi/16)) = 0.096 mm above the line, beyond the tolerance with the gap: the ends
  // come from the generator that faces the normal.
  Shape cyl;
  cyl.type = Shape::Type::kCylinder;
  cyl.radius = 0.005;
  cyl.length = 0.03;
  const Scene scene = OneShapeScene(cyl, Cube());
  CollisionWorld world(scene);
  const Mat3 along_x = Eigen::AngleAxisd(kPi / 2, Vec3::UnitY()).toRotationMatrix() * Yaw(kPi / 16);
  world.SetHandState(At(Vec3(0.0, 0.0, kHalf + 0.005 + kGap), along_x), VecX());
  ExpectSamePoints(world.LinkContacts(0, kTol, true), {Vec3(-0.015, 0.0, kHalf), Vec3(0.015, 0.0, kHalf)});
}

TEST(ContactPatchTest, ACornerOnAFaceStaysOnePoint) {
  // A 20 mm cube with its corner (-1, -1, -1) 10 mm pointing straight down onto the top face: only
  // that corner is within the tolerance (the next ones are 20 mm / sqrt(3) higher).
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.02, 0.02)), Cube());
  CollisionWorld world(scene);
  const Mat3 r = Eigen::Quaterniond::FromTwoVectors(Vec3(-1, -1, -1).normalized(), Vec3(0, 0, -1)).toRotationMatrix();
  const double reach = 0.01 * std::sqrt(3.0);
  world.SetHandState(At(Vec3(0.004, -0.003, kHalf + kGap + reach), r), VecX());
  const std::vector<ContactPoint> on = world.LinkContacts(0, kTol, true);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_TRUE(on[0].point.isApprox(Vec3(0.004, -0.003, kHalf), 1e-6)) << on[0].point.transpose();
  EXPECT_NEAR(on[0].distance, kGap, 1e-7);
  // A sphere touches at one point too.
  Shape ball;
  ball.type = Shape::Type::kSphere;
  ball.radius = 0.01;
  const Scene sphere = OneShapeScene(ball, Cube());
  CollisionWorld sphere_world(sphere);
  sphere_world.SetHandState(At(Vec3(0.0, 0.0, kHalf + kGap + 0.01)), VecX());
  EXPECT_EQ(sphere_world.LinkContacts(0, kTol, true).size(), 1u);
}

TEST(ContactPatchTest, CornersCloserThanTwoMillimetresAreOne) {
  // The pad of the first test centred at x = 34 mm: the overlap is x in [24, 25] mm, 1 mm wide, so
  // its corners pair up across x: the two ends y = -15 and 15 mm are left (x either 24 or 25 mm).
  const Scene scene = OneShapeScene(BoxShape(Vec3(0.02, 0.03, 0.01)), Cube());
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.034, 0.0, kHalf + 0.005 + kGap)), VecX());
  const std::vector<ContactPoint> on = world.LinkContacts(0, kTol, true);
  ASSERT_EQ(on.size(), 2u);
  for (const ContactPoint& cp : on) {
    EXPECT_GE(cp.point.x(), 0.024 - 1e-7);
    EXPECT_LE(cp.point.x(), 0.025 + 1e-7);
    EXPECT_NEAR(std::abs(cp.point.y()), 0.015, 1e-7);
  }
  EXPECT_NEAR(std::abs(on[0].point.y() - on[1].point.y()), 0.03, 1e-7);
}

}  // namespace
}  // namespace graspsim
