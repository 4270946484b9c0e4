// Tessellation of scene items into vertex lists (no GL): counts, normals, colours, passes.
#include "render/tessellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/mesh.h"

namespace graspsim {
namespace {

Vec3 Position(const Vertex& v) { return Vec3(v.p[0], v.p[1], v.p[2]); }
Vec3 Normal(const Vertex& v) { return Vec3(v.n[0], v.n[1], v.n[2]); }

// A 20 x 40 x 60 mm box turned 90 deg about z and centred on (1, 2, 3).
MeshItem BoxItem(Shading shading) {
  MeshItem item;
  item.mesh.parts.push_back(MakeBoxPart(Vec3(0.02, 0.04, 0.06)));
  item.pose = Pose(Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
  item.shading = shading;
  return item;
}

// Checks 12 triangles whose three corner normals are the outward unit normal of their face.
void ExpectOutwardBoxFaces(const Pass& pass) {
  ASSERT_EQ(pass.opaque.size(), 36u);
  const Vec3 centre(1, 2, 3);
  int per_axis[3] = {0, 0, 0};
  for (size_t t = 0; t < 12; ++t) {
    const Vec3 centroid = (Position(pass.opaque[3 * t]) + Position(pass.opaque[3 * t + 1]) +
                           Position(pass.opaque[3 * t + 2])) / 3.0;
    const Vec3 n = Normal(pass.opaque[3 * t]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    EXPECT_GT(n.dot(centroid - centre), 0.0) << "triangle " << t;
    for (int k = 1; k < 3; ++k) EXPECT_TRUE(Normal(pass.opaque[3 * t + k]).isApprox(n, 1e-6));
    int axis;
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(&axis), 1.0, 1e-6);  // along a world axis
    ++per_axis[axis];
  }
  for (int a = 0; a < 3; ++a) EXPECT_EQ(per_axis[a], 4);  // two faces, two triangles each
}

TEST(TessellationTest, BoxGivesTwelveOutwardTriangles) {
  Pass pass;
  AddMesh(BoxItem(Shading::kFlat), &pass);
  ExpectOutwardBoxFaces(pass);
  EXPECT_TRUE(pass.translucent.empty());
  EXPECT_TRUE(pass.lines.empty());
  // Turned 90 deg about z, the box spans 40 mm in x and 20 mm in y.
  Vec3 lo = Position(pass.opaque[0]), hi = lo;
  for (const Vertex& v : pass.opaque) {
    lo = lo.cwiseMin(Position(v));
    hi = hi.cwiseMax(Position(v));
  }
  EXPECT_TRUE(lo.isApprox(Vec3(0.98, 1.99, 2.97), 1e-6));
  EXPECT_TRUE(hi.isApprox(Vec3(1.02, 2.01, 3.03), 1e-6));
}

TEST(TessellationTest, SmoothShadingKeepsTheBoxEdgesSharp) {
  // The faces meet at 90 deg, beyond the 40 deg crease: the normals stay per face.
  Pass pass;
  AddMesh(BoxItem(Shading::kSmooth), &pass);
  ExpectOutwardBoxFaces(pass);
}

TEST(TessellationTest, ColoursAreRoundedBytesAndAlphaPicksTheList) {
  MeshItem item = BoxItem(Shading::kFlat);
  item.color = kContactColor;  // (0.9, 0.1, 0.1, 1): 229.5 and 25.5 round up
  Pass pass;
  AddMesh(item, &pass);
  const uint8_t expected[4] = {230, 26, 26, 255};
  for (int k = 0; k < 4; ++k) EXPECT_EQ(pass.opaque[0].c[k], expected[k]);
  item.color = kConeColor;  // alpha 0.35
  pass.Clear();
  AddMesh(item, &pass);
  EXPECT_TRUE(pass.opaque.empty());
  EXPECT_EQ(pass.translucent.size(), 36u);
  EXPECT_EQ(pass.translucent[0].c[3], 89);  // 0.35 * 255 = 89.25
}

TEST(TessellationTest, BadTriangleIndexThrows) {
  MeshItem item = BoxItem(Shading::kFlat);
  item.mesh.parts[0].triangles[3] = Eigen::Vector3i(0, 1, 8);
  Pass pass;
  EXPECT_THROW(AddMesh(item, &pass), std::invalid_argument);
}

TEST(TessellationTest, UnitSphereHasTwoTrianglesPerCellBesideThePoles) {
  // 6 segments, 3 rings: one triangle per segment at each pole ring, two in the middle ring.
  const std::vector<Vec3> unit = UnitSphereTriangles(6);
  ASSERT_EQ(unit.size(), 3u * 6u * (1 + 2 + 1));
  for (const Vec3& p : unit) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
  Sphere sphere;
  sphere.center = Vec3(0.1, 0.0, 0.0);
  sphere.radius = 0.5;
  Pass pass;
  AddSphere(sphere, unit, &pass);
  ASSERT_EQ(pass.opaque.size(), unit.size());
  for (const Vertex& v : pass.opaque) {
    EXPECT_NEAR((Position(v) - sphere.center).norm(), 0.5, 1e-6);
    EXPECT_TRUE(Normal(v).isApprox((Position(v) - sphere.center) / 0.5, 1e-5));
  }
}

TEST(TessellationTest, ArrowTriangleCounts) {
  // Per segment: shaft side 2, shaft cap 1, head side 1 (a cone, to a point), head cap 1.
  Arrow arrow;
  arrow.vector = Vec3(0, 0, 0.1);
  Pass pass;
  AddArrow(arrow, 6, &pass);
  EXPECT_EQ(pass.opaque.size(), 3u * 5u * 6u);
  // The tip is the arrow's end; nothing reaches past it.
  double top = 0.0;
  for (const Vertex& v : pass.opaque) top = std::max(top, static_cast<double>(v.p[2]));
  EXPECT_NEAR(top, 0.1, 1e-7);
  // All head, no shaft: head side and cap only.
  pass.Clear();
  arrow.head_fraction = 1.0;
  AddArrow(arrow, 6, &pass);
  EXPECT_EQ(pass.opaque.size(), 3u * 2u * 6u);
  // A zero vector draws nothing.
  pass.Clear();
  arrow.vector = Vec3::Zero();
  AddArrow(arrow, 6, &pass);
  EXPECT_TRUE(pass.Empty());
}

TEST(TessellationTest, FrictionConeHasOneTrianglePerSegment) {
  FrictionCone cone;
  cone.segments = 8;
  cone.mu = 0.5;
  cone.height = 0.02;
  Pass pass;
  AddFrictionCone(cone, &pass);
  ASSERT_EQ(pass.translucent.size(), 3u * 8u);  // kConeColor is translucent
  // Rim points at height 0.02 and radius mu * height = 0.01 around the z axis.
  for (const Vertex& v : pass.translucent) {
    const Vec3 p = Position(v);
    if (p.norm() < 1e-9) continue;  // the apex
    EXPECT_NEAR(p.z(), 0.02, 1e-7);
    EXPECT_NEAR(p.head<2>().norm(), 0.01, 1e-7);
  }
  pass.Clear();
  cone.segments = 2;
  AddFrictionCone(cone, &pass);
  EXPECT_TRUE(pass.Empty());
}

TEST(TessellationTest, WireBoxHasTwelveEdges) {
  WireBox box;
  box.box.min = Vec3(0, 0, 0);
  box.box.max = Vec3(1, 2, 3);
  box.width_px = 1.5;
  Pass pass;
  AddWireBox(box, &pass);
  ASSERT_EQ(pass.lines.size(), 1u);
  const std::vector<LineVertex>& ends = pass.lines.at(1.5);
  ASSERT_EQ(ends.size(), 24u);
  double total = 0.0;
  for (size_t i = 0; i < ends.size(); i += 2) {
    total += (Vec3(ends[i].p[0], ends[i].p[1], ends[i].p[2]) -
              Vec3(ends[i + 1].p[0], ends[i + 1].p[1], ends[i + 1].p[2])).norm();
  }
  EXPECT_NEAR(total, 4.0 * (1 + 2 + 3), 1e-6);  // four edges along each axis
}

TEST(TessellationTest, PassesSplitOnTopItemsAndScaleLineWidths) {
  RenderScene scene;
  scene.meshes.push_back(BoxItem(Shading::kFlat));
  scene.AddSphere(Vec3::Zero(), 0.01, kContactColor).on_top = true;
  scene.AddSegment(Vec3::Zero(), Vec3::UnitX(), kBoxColor, 2.0);
  const std::vector<Vec3> unit = UnitSphereTriangles(6);
  Pass normal, top;
  top.AddLine(Vec3::Zero(), Vec3::UnitY(), kBoxColor, 1.0);  // cleared by BuildPasses
  BuildPasses(scene, unit, 6, 3, &normal, &top);
  EXPECT_EQ(normal.opaque.size(), 36u);
  EXPECT_EQ(top.opaque.size(), unit.size());
  ASSERT_EQ(normal.lines.count(6.0), 1u);  // 2 px in the final image, drawn 3 times as large
  EXPECT_EQ(normal.lines.at(6.0).size(), 2u);
  EXPECT_TRUE(top.lines.at(1.0).empty());
  EXPECT_FALSE(top.Empty());
}

TEST(TessellationTest, TranslucentTrianglesSortBackToFront) {
  // Camera on +z looking down: eye-space depth grows more negative with lower world z.
  Camera camera;
  camera.eye = Vec3(0, 0, 5);
  camera.target = Vec3::Zero();
  camera.up = Vec3::UnitY();
  const Mat4 view = ViewMatrix(camera);
  Pass pass;
  const Vec3 n[3] = {Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  for (double z : {1.0, -2.0, 0.0}) {
    const Vec3 p[3] = {Vec3(0, 0, z), Vec3(1, 0, z), Vec3(0, 1, z)};
    pass.AddTriangle(p, n, kConeColor);
  }
  std::vector<Vertex> scratch;
  SortBackToFront(view, &pass.translucent, &scratch);
  ASSERT_EQ(pass.translucent.size(), 9u);
  EXPECT_EQ(pass.translucent[0].p[2], -2.0f);  // farthest first
  EXPECT_EQ(pass.translucent[3].p[2], 0.0f);
  EXPECT_EQ(pass.translucent[6].p[2], 1.0f);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(pass.translucent[6 + k].p[2], 1.0f);  // kept whole
}

}  // namespace
}  // namespace graspsim
