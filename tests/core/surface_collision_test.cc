// Distances, closest points and normals between link shapes and an object given as one
// non-convex triangle surface (the BVH proximity role), against analytic values.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision.h"
#include "core/mesh.h"
#include "core/scene.h"

namespace graspsim {
namespace {

constexpr int kSegments = 64;

// A closed thick-walled cup as one surface, outward-oriented: outer radius R, inner radius r,
// height h, bottom thickness b, the cavity open at the top (revolved profile, kSegments around).
MeshPart CupSurface(double R, double r, double h, double b) {
  // The profile from the bottom centre to the inner bottom centre, (radius, z).
  const std::vector<std::array<double, 2>> profile = {{0, 0}, {R, 0}, {R, h}, {r, h}, {r, b}, {0, b}};
  MeshPart part;
  part.name = "cup";
  // Ring k of profile point i (the centre points are single vertices).
  std::vector<std::vector<int>> ring(profile.size());
  for (size_t i = 0; i < profile.size(); ++i) {
    const int n = profile[i][0] == 0.0 ? 1 : kSegments;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * k / kSegments;
      ring[i].push_back(static_cast<int>(part.vertices.size()));
      part.vertices.emplace_back(profile[i][0] * std::cos(a), profile[i][0] * std::sin(a), profile[i][1]);
    }
  }
  auto at = [&](size_t i, int k) { return ring[i].size() == 1 ? ring[i][0] : ring[i][k % kSegments]; };
  for (size_t i = 0; i + 1 < profile.size(); ++i)
    for (int k = 0; k < kSegments; ++k) {
      const int a = at(i, k), bq = at(i, k + 1), c = at(i + 1, k + 1), d = at(i + 1, k);
      // Along the profile and counterclockwise around z, (a, b, c) and (a, c, d) face outward;
      // a centre point collapses one of the two.
      if (a != bq) part.triangles.emplace_back(a, bq, c);
      if (c != d) part.triangles.emplace_back(a, c, d);
    }
  return part;
}

// A palm carrying one box of `size`, and the cup as the object.
Scene CupScene(const Vec3& box_size) {
  Scene scene;
  Link palm;
  palm.name = "palm";
  Shape s;
  s.type = Shape::Type::kBox;
  s.box_size = box_size;
  palm.shapes.push_back(s);
  scene.hand.links.push_back(palm);
  MeshPart cup = CupSurface(0.04, 0.035, 0.1, 0.008);
  Mesh mesh;
  mesh.parts.push_back(cup);
  SceneObject& obj = scene.object;
  obj.mesh = mesh;
  obj.mass = 0.2;
  obj.mass_properties = ComputeMassProperties(mesh, 0.2, "cup");
  obj.bbox = ComputeBoundingBox(mesh);
  obj.rho = MaxVertexDistance(mesh, obj.mass_properties.com);
  obj.convex_parts = false;
  obj.surface = cup;
  return scene;
}

Pose At(const Vec3& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

TEST(SurfaceCollisionTest, TheCupIsOneClosedOutwardSurface) {
  const MeshPart cup = CupSurface(0.04, 0.035, 0.1, 0.008);
  EXPECT_TRUE(IsClosed(cup));
  EXPECT_FALSE(IsConvex(cup));
  double volume = 0.0;
  Vec3 first;
  Mat3 second;
  PartMoments(cup, &volume, &first, &second);
  // A 64-gon prism of circumradius R has area (64/2) R^2 sin(2 pi / 64).
  const double k = 0.5 * kSegments * std::sin(2.0 * kPi / kSegments);
  const double expected = k * (0.04 * 0.04 * 0.1 - 0.035 * 0.035 * (0.1 - 0.008));
  EXPECT_NEAR(volume, expected, 1e-12);
}

TEST(SurfaceCollisionTest, AboveTheRimTheDistanceIsToTheRim) {
  const Scene scene = CupScene(Vec3(0.01, 0.01, 0.01));
  CollisionWorld world(scene);
  // The box's bottom face 20 mm above the rim ring at radius 37.5 mm (between r and R).
  world.SetHandState(At(Vec3(0.0375, 0.0, 0.1 + 0.005 + 0.02)), VecX());
  ContactPoint cp;
  EXPECT_NEAR(world.LinkDistance(0, &cp), 0.02, 1e-7);
  EXPECT_TRUE(cp.normal.isApprox(Vec3(0, 0, -1), 1e-6)) << cp.normal.transpose();
  EXPECT_NEAR(cp.point.z(), 0.1, 1e-7);
  EXPECT_NEAR(cp.link_point.z(), 0.12, 1e-7);
  EXPECT_EQ(cp.part, 0);
}

// The pose of a box whose +x face is `gap` from the inner wall's flat centred at angle pi/64
// (the 64-gon's vertices are at multiples of 2 pi / 64; that flat lies at distance
// r cos(pi/64) from the axis), at height 50 mm.
Pose FacingTheInnerWall(double gap, double half_x, Vec3* u) {
  const double t = kPi / kSegments;
  *u = Vec3(std::cos(t), std::sin(t), 0.0);
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(t, Vec3::UnitZ()).toRotationMatrix();
  p.translation() = (0.035 * std::cos(t) - gap - half_x) * *u + Vec3(0, 0, 0.05);
  return p;
}

TEST(SurfaceCollisionTest, InsideTheCavityTheInnerWallIsSeen) {
  // A 10 x 2 x 10 mm box inside the cavity, its face 3 mm from a flat of the inner wall (the
  // face spans 1 mm either side of the flat's centre; the flat is 3.4 mm wide).
  const Scene scene = CupScene(Vec3(0.01, 0.002, 0.01));
  CollisionWorld world(scene);
  Vec3 u;
  world.SetHandState(FacingTheInnerWall(0.003, 0.005, &u), VecX());
  ContactPoint cp;
  const double d = world.LinkDistance(0, &cp);
  EXPECT_NEAR(d, 0.003, 1e-7);
  // From the hand into the object: along u, into the wall.
  EXPECT_GT(cp.normal.dot(u), 1.0 - 1e-9) << cp.normal.transpose();
  EXPECT_NEAR(cp.point.dot(u), 0.035 * std::cos(kPi / kSegments), 1e-7);
  // Strictly inside the object's convex hull, where a hull-based query would see penetration.
  EXPECT_LT(std::hypot(cp.point.x(), cp.point.y()), 0.04 - 0.004);
  // Within 0.1 mm: contacts on the inner wall, the face's patch.
  world.SetHandState(FacingTheInnerWall(0.00005, 0.005, &u), VecX());
  const std::vector<ContactPoint> contacts = world.LinkContacts(0, 1e-4);
  ASSERT_GE(contacts.size(), 1u);
  for (const ContactPoint& c : contacts) {
    EXPECT_NEAR(c.distance, 0.00005, 1e-8);
    EXPECT_GT(c.normal.dot(u), 1.0 - 1e-9);
    EXPECT_NEAR(c.point.dot(u), 0.035 * std::cos(kPi / kSegments), 1e-7);
  }
}

TEST(SurfaceCollisionTest, OverlapGivesANegativeDistanceAndTheWallNormal) {
  const Scene scene = CupScene(Vec3(0.01, 0.002, 0.01));
  CollisionWorld world(scene);
  Vec3 u;
  world.SetHandState(FacingTheInnerWall(-0.001, 0.005, &u), VecX());  // 1 mm into the wall
  ContactPoint cp;
  EXPECT_LT(world.LinkDistance(0, &cp), 0.0);
  EXPECT_GT(cp.normal.dot(u), 1.0 - 1e-9) << cp.normal.transpose();
}

TEST(SurfaceCollisionTest, AFaceOnAFaceIsAPatch) {
  // A 20 x 20 x 10 mm box lying flat on the cup's bottom inside the cavity (z = 8 mm), 0.05 mm
  // above it: its four lower corners are contacts, 20 mm apart, all with the normal -z.
  const Scene scene = CupScene(Vec3(0.02, 0.02, 0.01));
  CollisionWorld world(scene);
  world.SetHandState(At(Vec3(0.0, 0.0, 0.008 + 0.00005 + 0.005)), VecX());
  const std::vector<ContactPoint> contacts = world.LinkContacts(0, 1e-4);
  ASSERT_EQ(contacts.size(), 5u);  // the closest point, then the four corners
  int corners = 0;
  for (const ContactPoint& c : contacts) {
    EXPECT_TRUE(c.normal.isApprox(Vec3(0, 0, -1), 1e-6)) << c.normal.transpose();
    EXPECT_NEAR(c.point.z(), 0.008, 1e-7);
    EXPECT_NEAR(c.distance, 0.00005, 1e-8);
    corners += std::abs(std::abs(c.point.x()) - 0.01) < 1e-7 && std::abs(std::abs(c.point.y()) - 0.01) < 1e-7;
  }
  EXPECT_EQ(corners, 4);
  // Tilted by 1 degree about +y: the +x edge goes down; the -x corners are 0.35 mm higher,
  // beyond the tolerance.
  Pose tilted = At(Vec3(0.0, 0.0, 0.0));
  tilted.linear() = Eigen::AngleAxisd(Deg2Rad(1.0), Vec3::UnitY()).toRotationMatrix();
  const double lowest = 0.005 * std::cos(Deg2Rad(1.0)) + 0.01 * std::sin(Deg2Rad(1.0));
  tilted.translation() = Vec3(0, 0, 0.008 + 0.00005 + lowest);
  world.SetHandState(tilted, VecX());
  const std::vector<ContactPoint> edge = world.LinkContacts(0, 1e-4);
  ASSERT_GE(edge.size(), 2u);
  for (const ContactPoint& c : edge) EXPECT_GT(c.point.x(), 0.0);
}

TEST(SurfaceCollisionTest, HandDistanceAndPruningAgree) {
  const Scene scene = CupScene(Vec3(0.02, 0.02, 0.02));
  CollisionWorld world(scene);
  // Far beside the cup: 0.2 - 0.01 - 0.04 (the 64-gon's vertex at angle 0 is at R).
  world.SetHandState(At(Vec3(0.2, 0.0, 0.05)), VecX());
  int link = -1;
  EXPECT_NEAR(world.HandDistance(&link), 0.15, 1e-7);
  EXPECT_EQ(link, 0);
  // Beyond the bound the query is skipped (infinity), within it exact.
  EXPECT_TRUE(std::isinf(world.LinkDistance(0, nullptr, 0.1)));
  EXPECT_NEAR(world.LinkDistance(0, nullptr, 0.2), 0.15, 1e-7);
}

}  // namespace
}  // namespace graspsim
