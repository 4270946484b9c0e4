// Mesh checks and mass properties against closed forms worked out by hand.
#include "core/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"

namespace graspsim {
namespace {

Mesh OnePart(const MeshPart& part) {
  Mesh mesh;
  mesh.parts.push_back(part);
  return mesh;
}

void ExpectMatrixNear(const Mat3& expected, const Mat3& actual, double tolerance) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(expected(r, c), actual(r, c), tolerance) << "entry (" << r << ", " << c << ")";
    }
  }
}

// An L-shaped prism (non-convex): the unit square [0,2]x[0,2] minus [1,2]x[1,2], 1 thick.
MeshPart MakeLPart() {
  MeshPart part;
  part.name = "L";
  const double outline[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};  // CCW in xy
  for (int z = 0; z < 2; ++z) {
    for (const auto& p : outline) part.vertices.emplace_back(p[0], p[1], z);
  }
  // Caps: the L split into triangles (0 1 2) (0 2 3) (0 3 4) (0 4 5), all inside the L.
  for (int k = 1; k < 5; ++k) {
    part.triangles.emplace_back(0, k + 1, k);          // bottom, seen from -z
    part.triangles.emplace_back(6, 6 + k, 6 + k + 1);  // top, seen from +z
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    part.triangles.emplace_back(i, j, 6 + j);
    part.triangles.emplace_back(i, 6 + j, 6 + i);
  }
  return part;
}

TEST(MeshTest, CountsAndBoundingBox) {
  Mesh mesh = OnePart(MakeBoxPart(Vec3(1, 2, 3)));
  EXPECT_EQ(mesh.NumVertices(), 8);
  EXPECT_EQ(mesh.NumTriangles(), 12);
  EXPECT_FALSE(mesh.Empty());
  const BoundingBox box = ComputeBoundingBox(mesh);
  EXPECT_TRUE(box.min.isApprox(Vec3(-0.5, -1, -1.5)));
  EXPECT_TRUE(box.max.isApprox(Vec3(0.5, 1, 1.5)));
  EXPECT_TRUE(box.Size().isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE(box.Center().isZero());
  EXPECT_TRUE(Mesh().Empty());
  EXPECT_TRUE(ComputeBoundingBox(Mesh()).Size().isZero());
}

// Unit cube, 1 kg: volume 1, com at its centre, I = m (1 + 1)/12 = 1/6 on the diagonal.
TEST(MeshTest, UnitCubeMassProperties) {
  const MassProperties props = ComputeMassProperties(OnePart(MakeBoxPart(Vec3(1, 1, 1))), 1.0, "cube");
  EXPECT_NEAR(props.volume, 1.0, 1e-12);
  EXPECT_NEAR(props.mass, 1.0, 1e-12);
  EXPECT_NEAR(props.com.norm(), 0.0, 1e-12);
  ExpectMatrixNear(Mat3::Identity() / 6.0, props.inertia, 1e-12);
}

// Box a x b x c = 0.1 x 0.2 x 0.3 m, 2 kg: I_xx = m (b^2 + c^2)/12 = 2 (0.04 + 0.09)/12.
TEST(MeshTest, BoxMassPropertiesMatchClosedForm) {
  const double a = 0.1, b = 0.2, c = 0.3, m = 2.0;
  const MassProperties props = ComputeMassProperties(OnePart(MakeBoxPart(Vec3(a, b, c))), m, "box");
  EXPECT_NEAR(props.volume, a * b * c, 1e-15);
  const Mat3 expected = Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                             m * (a * a + b * b) / 12).asDiagonal();
  ExpectMatrixNear(expected, props.inertia, 1e-14);
}

// Moving the box changes its com by the translation but not its inertia about the com;
// rotating it by R turns the tensor into R I R^T.
TEST(MeshTest, TranslatedAndRotatedBox) {
  const double a = 0.1, b = 0.2, c = 0.3, m = 2.0;
  const Mat3 body = Vec3(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                         m * (a * a + b * b) / 12).asDiagonal();
  const Pose pose = PoseFromXyzRpy(Vec3(1.0, -2.0, 0.5), Vec3(0.3, -0.7, 1.1));
  Mesh moved = OnePart(MakeBoxPart(Vec3(a, b, c)));
  TransformMesh(pose, 1.0, &moved);
  const MassProperties props = ComputeMassProperties(moved, m, "moved box");
  EXPECT_NEAR(props.volume, a * b * c, 1e-14);
  EXPECT_TRUE(props.com.isApprox(pose.translation(), 1e-12));
  const Mat3 r = pose.linear();
  ExpectMatrixNear(r * body * r.transpose(), props.inertia, 1e-12);

  Mesh shifted = OnePart(MakeBoxPart(Vec3(a, b, c)));
  TransformMesh(PoseFromXyzRpy(Vec3(5, 5, 5), Vec3::Zero()), 1.0, &shifted);
  ExpectMatrixNear(body, ComputeMassProperties(shifted, m, "shifted box").inertia, 1e-11);
}

// Scale multiplies lengths before the pose: a unit cube scaled by 2 has volume 8.
TEST(MeshTest, TransformMeshScalesFirst) {
  Mesh mesh = OnePart(MakeBoxPart(Vec3(1, 1, 1)));
  TransformMesh(PoseFromXyzRpy(Vec3(1, 0, 0), Vec3::Zero()), 2.0, &mesh);
  const BoundingBox box = ComputeBoundingBox(mesh);
  EXPECT_TRUE(box.min.isApprox(Vec3(0, -1, -1)));
  EXPECT_TRUE(box.max.isApprox(Vec3(2, 1, 1)));
  EXPECT_NEAR(ComputeMassProperties(mesh, 1.0, "scaled").volume, 8.0, 1e-12);
}

// A prism on a regular n-gon of circumradius R is what MakeCylinderPart builds, so its exact
// figures are known: n triangles (0, p_k, p_k+1) of area R^2 sin(t)/2, t = 2 pi/n, each with
// polar moment (area/6)(|p|^2 + |q|^2 + p.q) = (area/6) R^2 (2 + cos t). Hence
//   volume = h n R^2 sin(t)/2,  I_zz = m R^2 (2 + cos t)/6,  I_xx = I_yy = m (R^2 (2 + cos t) + h^2)/12,
// which tend to the cylinder's m r^2/2 and m (3 r^2 + h^2)/12 as n grows.
TEST(MeshTest, CylinderMatchesRegularPrism) {
  const double r = 0.05, h = 0.12, m = 0.3;
  const int n = 24;
  const double t = 2 * kPi / n;
  const MeshPart part = MakeCylinderPart(r, h, n);
  EXPECT_TRUE(IsClosed(part));
  EXPECT_TRUE(IsConvex(part));
  const MassProperties props = ComputeMassProperties(OnePart(part), m, "cylinder");
  EXPECT_NEAR(props.volume, h * n * r * r * std::sin(t) / 2, 1e-15);
  EXPECT_NEAR(props.com.norm(), 0.0, 1e-15);
  const double izz = m * r * r * (2 + std::cos(t)) / 6;
  const double ixx = m * (r * r * (2 + std::cos(t)) + h * h) / 12;
  ExpectMatrixNear(Vec3(ixx, ixx, izz).asDiagonal(), props.inertia, 1e-15);
  // Against the round cylinder: the prism's area deficit is 1 - sin(t)/t ~ t^2/6 = 1.1% at
  // n = 24, and its I_zz deficit (1 - (2 + cos t)/3) ~ t^2/6 as well, so 2% bounds both.
  EXPECT_NEAR(props.volume, kPi * r * r * h, 0.02 * kPi * r * r * h);
  EXPECT_NEAR(props.inertia(2, 2), m * r * r / 2, 0.02 * m * r * r / 2);
  EXPECT_NEAR(props.inertia(0, 0), m * (3 * r * r + h * h) / 12, 0.02 * m * (3 * r * r + h * h) / 12);
}

// Sphere of radius r: volume 4/3 pi r^3, I = 2/5 m r^2. With 64 rings x 128 segments the
// inscribed polyhedron's deficits are of order (pi/64)^2/6 ~ 4e-4 for each direction, so 2e-3
// relative bounds volume and inertia; the symmetric mesh keeps the com at the centre.
TEST(MeshTest, SphereMatchesClosedForm) {
  const double r = 0.04, m = 0.5;
  const MeshPart part = MakeSpherePart(r, 64, 128);
  EXPECT_TRUE(IsClosed(part));
  EXPECT_TRUE(IsConvex(part));
  const MassProperties props = ComputeMassProperties(OnePart(part), m, "sphere");
  EXPECT_NEAR(props.volume, 4.0 / 3.0 * kPi * r * r * r, 2e-3 * 4.0 / 3.0 * kPi * r * r * r);
  EXPECT_NEAR(props.com.norm(), 0.0, 1e-12);
  const double i = 0.4 * m * r * r;
  ExpectMatrixNear(Vec3(i, i, i).asDiagonal(), props.inertia, 2e-3 * i);
  EXPECT_NEAR(MaxVertexDistance(OnePart(part), Vec3::Zero()), r, 1e-15);
}

// Two unit cubes side by side along x (centres at 0 and 1) are one 2 x 1 x 1 box of centre 0.5:
// I_xx = m (1 + 1)/12, I_yy = I_zz = m (4 + 1)/12.
TEST(MeshTest, TwoPartsSumToTheWhole) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(1, 1, 1), "left"));
  MeshPart right = MakeBoxPart(Vec3(1, 1, 1), "right");
  for (Vec3& v : right.vertices) v.x() += 1.0;
  mesh.parts.push_back(right);
  const double m = 3.0;
  const MassProperties props = ComputeMassProperties(mesh, m, "two boxes");
  EXPECT_NEAR(props.volume, 2.0, 1e-12);
  EXPECT_TRUE(props.com.isApprox(Vec3(0.5, 0, 0)));
  ExpectMatrixNear(Vec3(m * 2 / 12, m * 5 / 12, m * 5 / 12).asDiagonal(), props.inertia, 1e-12);

  // PartMoments adds up the same way: the parts' moments sum to the whole box's.
  double v_left, v_right, v_whole;
  Vec3 f_left, f_right, f_whole;
  Mat3 s_left, s_right, s_whole;
  PartMoments(mesh.parts[0], &v_left, &f_left, &s_left);
  PartMoments(mesh.parts[1], &v_right, &f_right, &s_right);
  MeshPart whole = MakeBoxPart(Vec3(2, 1, 1));
  for (Vec3& v : whole.vertices) v.x() += 0.5;
  PartMoments(whole, &v_whole, &f_whole, &s_whole);
  EXPECT_NEAR(v_left + v_right, v_whole, 1e-12);
  EXPECT_TRUE((f_left + f_right).isApprox(f_whole, 1e-12));
  EXPECT_TRUE((s_left + s_right).isApprox(s_whole, 1e-12));
}

TEST(MeshTest, BoxWithMissingTriangleIsOpenAndRejected) {
  MeshPart part = MakeBoxPart(Vec3(1, 1, 1), "lid");
  EXPECT_TRUE(IsClosed(part));
  part.triangles.pop_back();
  EXPECT_FALSE(IsClosed(part));
  try {
    ComputeMassProperties(OnePart(part), 1.0, "objects/broken.obj");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "objects/broken.obj");
    EXPECT_NE(std::string(e.what()).find("objects/broken.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lid"), std::string::npos) << e.what();
  }
}

// Flipping one triangle keeps every edge paired but breaks the opposite orientation.
TEST(MeshTest, InconsistentWindingIsNotClosed) {
  MeshPart part = MakeBoxPart(Vec3(1, 1, 1));
  std::swap(part.triangles[0][1], part.triangles[0][2]);
  EXPECT_FALSE(IsClosed(part));
}

TEST(MeshTest, InsideOutMeshAndBadMassAreRejected) {
  MeshPart inverted = MakeBoxPart(Vec3(1, 1, 1), "inverted");
  for (Eigen::Vector3i& t : inverted.triangles) std::swap(t[1], t[2]);
  EXPECT_TRUE(IsClosed(inverted));
  EXPECT_THROW(ComputeMassProperties(OnePart(inverted), 1.0, "inverted.obj"), InputError);
  const Mesh box = OnePart(MakeBoxPart(Vec3(1, 1, 1)));
  EXPECT_THROW(ComputeMassProperties(box, 0.0, "box.obj"), InputError);
  EXPECT_THROW(ComputeMassProperties(box, -1.0, "box.obj"), InputError);
  EXPECT_THROW(ComputeMassProperties(box, std::nan(""), "box.obj"), InputError);
  EXPECT_THROW(ComputeMassProperties(Mesh(), 1.0, "empty.obj"), InputError);
}

TEST(MeshTest, ConvexityOfBoxAndL) {
  EXPECT_TRUE(IsConvex(MakeBoxPart(Vec3(1, 2, 3))));
  const MeshPart l = MakeLPart();
  EXPECT_TRUE(IsClosed(l));
  EXPECT_FALSE(IsConvex(l));
  // The L is three unit cubes: volume 3.
  EXPECT_NEAR(ComputeMassProperties(OnePart(l), 1.0, "L").volume, 3.0, 1e-12);
}

// The hull of a unit cube's corners plus interior points is the cube again.
TEST(MeshTest, ConvexHullOfCubeCornersAndInteriorPoints) {
  std::vector<Vec3> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 0.5);
  points.emplace_back(0.2, 0.7, 0.4);
  points.emplace_back(0.9, 0.1, 0.3);
  const MeshPart hull = ConvexHullPart(points, "hull");
  EXPECT_EQ(hull.name, "hull");
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_TRUE(IsClosed(hull));
  EXPECT_TRUE(IsConvex(hull));
  const MassProperties props = ComputeMassProperties(OnePart(hull), 1.0, "hull");
  EXPECT_NEAR(props.volume, 1.0, 1e-12);
  EXPECT_TRUE(props.com.isApprox(Vec3(0.5, 0.5, 0.5), 1e-12));
  ExpectMatrixNear(Mat3::Identity() / 6.0, props.inertia, 1e-12);
  // Hull vertices are the input points exactly.
  for (const Vec3& v : hull.vertices) {
    EXPECT_TRUE(v.x() == 0.0 || v.x() == 1.0);
    EXPECT_TRUE(v.y() == 0.0 || v.y() == 1.0);
    EXPECT_TRUE(v.z() == 0.0 || v.z() == 1.0);
  }
}

// A regular octahedron |x|+|y|+|z| <= 1 has volume 4/3 and triangular faces only.
TEST(MeshTest, ConvexHullOfOctahedron) {
  const std::vector<Vec3> points = {Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),
                                    Vec3(0, -1, 0), Vec3(0, 0, 1),  Vec3(0, 0, -1)};
  const MeshPart hull = ConvexHullPart(points, "octahedron");
  EXPECT_EQ(hull.triangles.size(), 8u);
  EXPECT_NEAR(ComputeMassProperties(OnePart(hull), 1.0, "octahedron").volume, 4.0 / 3.0, 1e-12);
}

TEST(MeshTest, ConvexHullOfFlatPointsThrows) {
  const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
                                    Vec3(0.5, 0.5, 0)};
  EXPECT_THROW(ConvexHullPart(square, "flat"), std::invalid_argument);
  EXPECT_THROW(ConvexHullPart({Vec3(0, 0, 0), Vec3(1, 0, 0)}, "two"), std::invalid_argument);
}

// The farthest corner of the unit cube centred at 0 from (0.5, 0.5, 0.5) is (-0.5, -0.5, -0.5).
TEST(MeshTest, MaxVertexDistance) {
  const Mesh cube = OnePart(MakeBoxPart(Vec3(1, 1, 1)));
  EXPECT_NEAR(MaxVertexDistance(cube, Vec3::Zero()), std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(MaxVertexDistance(cube, Vec3(0.5, 0.5, 0.5)), std::sqrt(3.0), 1e-15);
  EXPECT_EQ(MaxVertexDistance(Mesh(), Vec3::Zero()), 0.0);
}

}  // namespace
}  // namespace graspsim
