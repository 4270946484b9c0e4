// Mesh import repairs: welding, dropped triangles, orientation, holes, non-manifold edges and the
// filled copy, each against figures counted by hand.
#include "core/mesh_repair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <regex>
#include <set>
#include <stdexcept>

#include "core/error.h"
#include "core/mesh.h"
#include "core/scene.h"

namespace graspsim {
namespace {

// `part` as a triangle soup: every triangle with its own three vertices; the triangles whose
// index is in `reversed` wound the other way (inward).
MeshPart Soup(const MeshPart& part, const std::set<int>& reversed = {}) {
  MeshPart soup;
  soup.name = part.name;
  for (int t = 0; t < static_cast<int>(part.triangles.size()); ++t) {
    Eigen::Vector3i tri = part.triangles[t];
    if (reversed.count(t)) std::swap(tri[1], tri[2]);
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(part.vertices[tri[k]]);
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  return soup;
}

Mesh OnePart(const MeshPart& part) {
  Mesh mesh;
  mesh.parts.push_back(part);
  return mesh;
}

// A box from `min` to `min + size`.
MeshPart Box(const Vec3& size, const Vec3& min = Vec3::Zero()) {
  MeshPart box = MakeBoxPart(size);
  for (Vec3& v : box.vertices) v += min + 0.5 * size;
  return box;
}

// The box without its +z face (MakeBoxPart's triangles 2 and 3).
MeshPart OpenBox(const Vec3& size) {
  MeshPart box = Box(size);
  box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);
  return box;
}

MassProperties Mass(const MeshPart& part, double mass) {
  double volume = 0.0;
  Vec3 first;
  Mat3 second;
  PartMoments(part, &volume, &first, &second);
  return MassPropertiesFromMoments(mass, volume, first, second);
}

MeshPart Repair(const Mesh& mesh, MeshRepairReport* report, double weld_tolerance = 1e-6) {
  MeshRepairOptions options;
  options.weld_tolerance = weld_tolerance;
  return RepairSurface(mesh, options, "m.obj", report);
}

void ExpectRepairError(const Mesh& mesh, const std::string& pattern) {
  try {
    Repair(mesh, nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "m.obj");
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(pattern))) << e.what();
  }
}

TEST(MeshRepairTest, UnweldedCubeBecomesEightVerticesWoundOutward) {
  // 12 triangles, 36 vertices, 3 of them inward: 36 - 8 = 28 vertices go.
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(Soup(Box(Vec3(0.1, 0.2, 0.3)), {1, 4, 7})), &r);
  EXPECT_EQ(r.input_vertices, 36);
  EXPECT_EQ(r.input_triangles, 12);
  EXPECT_EQ(r.welded_vertices, 28);
  EXPECT_EQ(r.degenerate_triangles, 0);
  EXPECT_EQ(r.duplicate_triangles, 0);
  EXPECT_EQ(r.flipped_faces, 3);
  EXPECT_EQ(r.holes, 0);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.non_manifold_edges, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.volume, 0.006, 1e-15);
  ASSERT_EQ(s.vertices.size(), 8u);
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_TRUE(IsClosed(s));
  EXPECT_GT(PartVolume(s), 0.0);
  // Lexicographic order: x, then y, then z.
  EXPECT_EQ(s.vertices[0], Vec3(0, 0, 0));
  EXPECT_EQ(s.vertices[1], Vec3(0, 0, 0.3));
  EXPECT_EQ(s.vertices[2], Vec3(0, 0.2, 0));
  EXPECT_EQ(s.vertices[7], Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(r.Summary(),
            "welded 28 vertices, 0 degenerate, 0 duplicate, 3 flipped, 0 holes, 0 non-manifold edges, 1 component");
  EXPECT_TRUE(r.Repaired());
}

TEST(MeshRepairTest, InsideOutCubeIsTurned) {
  std::set<int> all;
  for (int t = 0; t < 12; ++t) all.insert(t);
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(Soup(Box(Vec3(0.1, 0.1, 0.1)), all)), &r);
  EXPECT_EQ(r.flipped_faces, 12);
  EXPECT_NEAR(PartVolume(s), 1e-3, 1e-17);
}

TEST(MeshRepairTest, AWeldedClosedMeshIsLeftAsItIs) {
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(Box(Vec3(0.1, 0.1, 0.1))), &r);
  EXPECT_FALSE(r.Repaired());
  EXPECT_EQ(r.input_vertices, 8);
  EXPECT_EQ(r.welded_vertices, 0);
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(FilledCopy(s).triangles, s.triangles);  // nothing to fill
  EXPECT_EQ(FilledCopy(s).vertices, s.vertices);
}

// Copies of a corner 1e-10 m apart weld within the default tolerance (1e-6 of the diagonal,
// 0.17 um here) to the lexicographically smallest copy, here the exact corner; with tolerance 0
// nothing welds and every triangle is a component of its own with one hole.
TEST(MeshRepairTest, NearCoincidentCopiesWeldToTheSmallestCopy) {
  MeshPart soup = Soup(Box(Vec3(0.1, 0.1, 0.1)));
  std::map<std::array<double, 3>, int> seen;
  for (Vec3& v : soup.vertices) {
    const int copy = seen[{v.x(), v.y(), v.z()}]++;
    v.x() += 1e-10 * copy;
  }
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(soup), &r);
  EXPECT_EQ(r.welded_vertices, 28);
  EXPECT_TRUE(r.closed);
  for (const Vec3& v : s.vertices)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(v[k] == 0.0 || v[k] == 0.1) << v.transpose();
  EXPECT_NEAR(r.volume, 1e-3, 1e-18);

  MeshRepairReport exact;
  Repair(OnePart(soup), &exact, 0.0);
  EXPECT_EQ(exact.welded_vertices, 0);  // no two copies at exactly one position
  EXPECT_EQ(exact.components, 12);
  EXPECT_EQ(exact.boundary_edges, 36);
  EXPECT_EQ(exact.holes, 12);
  EXPECT_FALSE(exact.closed);
  EXPECT_EQ(exact.volume, 0.0);
}

TEST(MeshRepairTest, DegenerateAndDuplicateTrianglesAreDropped) {
  MeshPart box = Box(Vec3(1, 1, 1));
  const int mid = static_cast<int>(box.vertices.size());
  box.vertices.emplace_back(0.5, 0, 0);                   // on the edge from vertex 0 to vertex 1
  box.triangles.emplace_back(0, mid, 1);                  // zero area: degenerate
  const int copy = static_cast<int>(box.vertices.size());
  box.vertices.push_back(box.vertices[3]);
  box.triangles.emplace_back(3, copy, 5);                 // two corners welded together: degenerate
  box.triangles.push_back(box.triangles[0]);              // the same triangle again: duplicate
  const Eigen::Vector3i t1 = box.triangles[1];
  box.triangles.emplace_back(t1[0], t1[2], t1[1]);        // reversed: duplicate
  box.triangles.emplace_back(t1[1], t1[2], t1[0]);        // rotated: duplicate
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(box), &r);
  EXPECT_EQ(r.input_vertices, 10);
  EXPECT_EQ(r.input_triangles, 17);
  EXPECT_EQ(r.welded_vertices, 1);  // the copy of vertex 3
  EXPECT_EQ(r.degenerate_triangles, 2);
  EXPECT_EQ(r.duplicate_triangles, 3);
  // Triangle 1, (0, 3, 1), and its reversed copy are (0, 7, 5) and (0, 5, 7) in the welded
  // numbering (lexicographic: the mid-edge vertex is 4, vertex 1 is 5, vertex 3 is 7); the
  // reversed copy comes first in canonical order, is kept, and is turned back.
  EXPECT_EQ(r.flipped_faces, 1);
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(s.vertices.size(), 8u);  // the mid-edge vertex, now unused, is gone
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_NEAR(r.volume, 1.0, 1e-14);
  EXPECT_EQ(r.Summary(),
            "welded 1 vertex, 2 degenerate, 3 duplicate, 1 flipped, 0 holes, 0 non-manifold edges, 1 component");
}

// A cube without its top: 4 boundary edges in one loop; the filled copy closes it with a fan of
// 4 triangles about the face centre, so it is the whole cube.
TEST(MeshRepairTest, OpenCubeHasOneHoleAndItsFilledCopyIsTheCube) {
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(Soup(OpenBox(Vec3(0.1, 0.2, 0.3)), {0, 5})), &r);
  EXPECT_EQ(r.holes, 1);
  EXPECT_EQ(r.boundary_edges, 4);
  EXPECT_EQ(r.flipped_faces, 2);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.volume, 0.0);
  EXPECT_EQ(r.Summary(),
            "welded 22 vertices, 0 degenerate, 0 duplicate, 2 flipped, 1 hole, 0 non-manifold edges, 1 component");
  const MeshPart filled = FilledCopy(s);
  ASSERT_EQ(filled.vertices.size(), 9u);
  EXPECT_EQ(filled.triangles.size(), 14u);
  EXPECT_TRUE(filled.vertices.back().isApprox(Vec3(0.05, 0.1, 0.3), 1e-15));
  EXPECT_TRUE(IsClosed(filled));
  const MassProperties m = Mass(filled, 0.6);
  EXPECT_NEAR(m.volume, 0.006, 1e-16);
  EXPECT_TRUE(m.com.isApprox(Vec3(0.05, 0.1, 0.15), 1e-12));
  // Box: I = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2) = diag(0.0065, 0.005, 0.0025) kg m^2.
  EXPECT_TRUE(m.inertia.isApprox(Vec3(0.0065, 0.005, 0.0025).asDiagonal().toDenseMatrix(), 1e-12)) << m.inertia;
}

// An open box wound inward throughout is turned so that its filled copy has positive volume.
TEST(MeshRepairTest, InwardOpenBoxIsTurnedByItsFilledVolume) {
  MeshPart open = OpenBox(Vec3(1, 1, 1));
  for (Eigen::Vector3i& t : open.triangles) std::swap(t[1], t[2]);
  MeshRepairReport r;
  const MeshPart s = Repair(OnePart(open), &r);
  EXPECT_EQ(r.flipped_faces, 10);
  EXPECT_NEAR(PartVolume(FilledCopy(s)), 1.0, 1e-14);
}

// Cube A = [0,1]^3 and cube B = [1,2] x [1,2] x [0,1] meet along the edge x = y = 1: 4 triangles
// use it. Each cube is oriented on its own (B given inside out: its 12 triangles flip).
TEST(MeshRepairTest, TwoCubesSharingAnEdgeHaveOneNonManifoldEdge) {
  Mesh mesh;
  mesh.parts.push_back(Box(Vec3(1, 1, 1)));
  MeshPart b = Box(Vec3(1, 1, 1), Vec3(1, 1, 0));
  for (Eigen::Vector3i& t : b.triangles) std::swap(t[1], t[2]);
  mesh.parts.push_back(b);
  MeshRepairReport r;
  const MeshPart s = Repair(mesh, &r);
  EXPECT_EQ(r.input_vertices, 16);
  EXPECT_EQ(r.welded_vertices, 2);  // (1, 1, 0) and (1, 1, 1)
  EXPECT_EQ(r.non_manifold_edges, 1);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.holes, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.flipped_faces, 12);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.volume, 0.0);
  EXPECT_EQ(s.vertices.size(), 14u);
  EXPECT_NEAR(PartVolume(s), 2.0, 1e-14);
  EXPECT_NE(r.Summary().find("1 non-manifold edge, 1 component"), std::string::npos) << r.Summary();
}

TEST(MeshRepairTest, SeparateCubesAreSeparateComponentsEachTurnedOutward) {
  Mesh mesh;
  mesh.parts.push_back(Soup(Box(Vec3(1, 1, 1))));
  MeshPart b = Box(Vec3(1, 2, 3), Vec3(5, 0, 0));
  for (Eigen::Vector3i& t : b.triangles) std::swap(t[1], t[2]);
  mesh.parts.push_back(b);
  MeshRepairReport r;
  const MeshPart s = Repair(mesh, &r);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.flipped_faces, 12);
  EXPECT_EQ(r.welded_vertices, 28);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.volume, 1.0 + 6.0, 1e-13);
  EXPECT_EQ(r.Summary(),
            "welded 28 vertices, 0 degenerate, 0 duplicate, 12 flipped, 0 holes, 0 non-manifold edges, 2 components");
}

// The same triangles in another order, with their corners rotated (winding kept) and spread
// over parts in another way, give the same surface, report and mass properties.
TEST(MeshRepairTest, TheResultDoesNotDependOnTheOrderOfTheTriangles) {
  MeshPart sphere = MakeSpherePart(0.05, 8, 12);  // open: the 12 triangles at the north pole removed
  sphere.triangles.erase(std::remove_if(sphere.triangles.begin(), sphere.triangles.end(),
                                        [](const Eigen::Vector3i& t) { return (t.array() == 0).any(); }),
                         sphere.triangles.end());
  ASSERT_EQ(sphere.triangles.size(), 14u * 12 - 12);  // 12 segments x (2 caps + 2 x 6 bands)
  std::set<int> reversed;
  for (int t = 0; t < static_cast<int>(sphere.triangles.size()); t += 7) reversed.insert(t);
  const MeshPart soup = Soup(sphere, reversed);
  MeshRepairReport r0;
  const MeshPart s0 = Repair(OnePart(soup), &r0);
  EXPECT_EQ(r0.holes, 1);
  EXPECT_EQ(r0.boundary_edges, 12);
  EXPECT_EQ(r0.flipped_faces, static_cast<int>(reversed.size()));
  const MassProperties m0 = Mass(FilledCopy(s0), 1.0);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> order(soup.triangles.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Mesh shuffled;
    shuffled.parts.resize(3);
    for (size_t k = 0; k < order.size(); ++k) {
      MeshPart& part = shuffled.parts[k % 3];
      const Eigen::Vector3i& t = soup.triangles[order[k]];
      const int turn = static_cast<int>(rng() % 3);
      const int base = static_cast<int>(part.vertices.size());
      for (int c = 0; c < 3; ++c) part.vertices.push_back(soup.vertices[t[(c + turn) % 3]]);
      part.triangles.emplace_back(base, base + 1, base + 2);
    }
    MeshRepairReport r;
    const MeshPart s = Repair(shuffled, &r);
    EXPECT_EQ(s.vertices, s0.vertices) << trial;
    EXPECT_EQ(s.triangles, s0.triangles) << trial;
    EXPECT_EQ(r.Summary(), r0.Summary());
    const MassProperties m = Mass(FilledCopy(s), 1.0);
    EXPECT_EQ(m.volume, m0.volume);
    EXPECT_EQ(m.com, m0.com);
    EXPECT_EQ(m.inertia, m0.inertia);
  }
}

TEST(MeshRepairTest, NonFiniteVertex) {
  MeshPart box = Box(Vec3(1, 1, 1));
  box.vertices[5].y() = std::nan("");
  ExpectRepairError(OnePart(box), "non-finite vertex");
  box.vertices[5].y() = INFINITY;
  ExpectRepairError(OnePart(box), "non-finite vertex");
}

TEST(MeshRepairTest, AllDegenerate) {
  // Every triangle has its corners on one line or two corners at one point.
  MeshPart line;
  line.name = "line";
  for (int i = 0; i < 4; ++i) line.vertices.emplace_back(0.1 * i, 0.2 * i, 0.0);
  line.vertices.emplace_back(0.3, 0.6, 1e-12);
  line.triangles = {{0, 1, 2}, {1, 3, 2}, {0, 3, 4}};
  ExpectRepairError(OnePart(line), "no triangle left after repair \\(all 3 triangles");
}

TEST(MeshRepairTest, SingleFlatSheet) {
  MeshPart sheet;
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  ExpectRepairError(OnePart(sheet), "a single flat sheet has no volume");
  // Both sides of the sheet: the back faces are duplicates, and what is left is one sheet.
  sheet.triangles.insert(sheet.triangles.end(), {{0, 2, 1}, {0, 3, 2}});
  ExpectRepairError(OnePart(sheet), "a single flat sheet has no volume");
  // A tilted sheet within 1e-9 m of its plane: still flat (tolerance 1e-6 x 1.73 m).
  sheet.vertices = {{0, 0, 0}, {1, 0, 1}, {1, 1, 1 + 1e-9}, {0, 1, 0}};
  ExpectRepairError(OnePart(sheet), "a single flat sheet has no volume");
}

TEST(MeshRepairTest, BadWeldToleranceIsAProgrammingError) {
  EXPECT_THROW(Repair(OnePart(Box(Vec3(1, 1, 1))), nullptr, -1e-6), std::invalid_argument);
  EXPECT_THROW(Repair(OnePart(Box(Vec3(1, 1, 1))), nullptr, 0.5), std::invalid_argument);
}

// A 100,000-triangle soup (a sphere of 201 rings x 250 segments, 2 x 250 x 200 triangles, each
// with its own corners): 300,000 vertices weld to the sphere's 2 + 199 x 250 = 49,752, closed,
// with the volume of the indexed sphere. Prints the time RepairSurface takes.
TEST(MeshRepairTest, HundredThousandTriangleSoup) {
  const MeshPart sphere = MakeSpherePart(0.05, 201, 250);
  ASSERT_EQ(sphere.triangles.size(), 100000u);
  const Mesh soup = OnePart(Soup(sphere));
  const auto start = std::chrono::steady_clock::now();
  MeshRepairReport r;
  const MeshPart s = Repair(soup, &r);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("RepairSurface on a %d-triangle soup: %.3f s\n", r.input_triangles, seconds);
  EXPECT_EQ(r.input_vertices, 300000);
  EXPECT_EQ(r.welded_vertices, 300000 - 50002);
  EXPECT_EQ(s.vertices.size(), 50002u);
  EXPECT_EQ(r.degenerate_triangles, 0);
  EXPECT_EQ(r.flipped_faces, 0);
  EXPECT_EQ(r.components, 1);
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.volume, PartVolume(sphere), 1e-15);

  // Loaded as an object: the soup is a surface object; the indexed sphere one closed convex part
  // (tested against its hull).
  auto timed = [](const Mesh& mesh, const char* what) {
    const auto t0 = std::chrono::steady_clock::now();
    const SceneObject obj = MakeSceneObject(mesh, 1.0, what);
    std::printf("MakeSceneObject, %s: %.3f s\n", what,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return obj;
  };
  EXPECT_FALSE(timed(soup, "100,000-triangle soup").convex_parts);
  EXPECT_TRUE(timed(OnePart(sphere), "indexed 100,000-triangle sphere").convex_parts);
}

}  // namespace
}  // namespace graspsim
