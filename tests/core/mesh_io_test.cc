// Mesh files: OBJ groups survive a write-read round trip, STL and PLY load, errors name the file.
#include "core/mesh_io.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed with the test.
class MeshIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("graspsim_mesh_io_" + std::string(info->name()) + "_" +
                                        std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

std::vector<std::array<double, 3>> SortedVertices(const MeshPart& part) {
  std::vector<std::array<double, 3>> out;
  for (const Vec3& v : part.vertices) out.push_back({v.x(), v.y(), v.z()});
  std::sort(out.begin(), out.end());
  return out;
}

// The file holds the shortest decimal of each double, but assimp (as Debian builds it) stores
// coordinates as float: a vertex of size < 1 m comes back within 2^-24 ~ 6e-8 m.
void ExpectSameVertices(const MeshPart& expected, const MeshPart& actual) {
  const auto e = SortedVertices(expected);
  const auto a = SortedVertices(actual);
  ASSERT_EQ(e.size(), a.size());
  for (size_t i = 0; i < e.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(e[i][k], a[i][k], 1e-7) << "vertex " << i;
  }
}

double Volume(const MeshPart& part) {
  double volume;
  Vec3 first;
  Mat3 second;
  PartMoments(part, &volume, &first, &second);
  return volume;
}

// A unit cube [0,1]^3 as ASCII STL: 12 facets, outward CCW, each vertex repeated per facet.
std::string CubeStl() {
  const int quads[6][4][3] = {
      {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {{0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0}},
      {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}};
  std::string s = "solid cube\n";
  for (const auto& q : quads) {
    const int order[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (const auto& o : order) {
      s += "facet normal 0 0 0\nouter loop\n";
      for (int k : o) {
        s += "vertex " + std::to_string(q[k][0]) + " " + std::to_string(q[k][1]) + " " +
             std::to_string(q[k][2]) + "\n";
      }
      s += "endloop\nendfacet\n";
    }
  }
  return s + "endsolid cube\n";
}

// The same cube as ASCII PLY with quad faces (assimp triangulates them).
const char kCubePly[] = R"(ply
format ascii 1.0
element vertex 8
property float x
property float y
property float z
element face 6
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 3 7 6 2
4 0 4 7 3
4 1 2 6 5
)";

TEST_F(MeshIoTest, ObjRoundTripKeepsGroupsAndVertices) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(0.1, 0.2, 0.3), "body"));
  MeshPart handle = MakeCylinderPart(0.01, 0.05, 8, "handle");
  for (Vec3& v : handle.vertices) v += Vec3(0.2, 1.0 / 3.0, 0.0);  // digits that need care
  mesh.parts.push_back(handle);
  const std::string path = Path("two.obj");
  WriteObj(mesh, path, "two parts\nsecond line");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);  // no temporary left

  const Mesh loaded = LoadMesh(path);
  ASSERT_EQ(loaded.parts.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(loaded.parts[i].name, mesh.parts[i].name);
    EXPECT_EQ(loaded.parts[i].triangles.size(), mesh.parts[i].triangles.size());
    ExpectSameVertices(mesh.parts[i], loaded.parts[i]);
    EXPECT_TRUE(IsClosed(loaded.parts[i]));
    // Same winding: the same positive volume (to single precision, see ExpectSameVertices).
    EXPECT_NEAR(Volume(loaded.parts[i]), Volume(mesh.parts[i]), 1e-6 * Volume(mesh.parts[i]));
    EXPECT_GT(Volume(loaded.parts[i]), 0.0);
  }
  std::ifstream in(path);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "# two parts");
}

TEST_F(MeshIoTest, ScaleMultipliesCoordinates) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(10, 20, 30), "box_mm"));
  const std::string path = Path("box_mm.obj");
  WriteObj(mesh, path);
  const Mesh loaded = LoadMesh(path, 0.001);
  EXPECT_TRUE(ComputeBoundingBox(loaded).Size().isApprox(Vec3(0.01, 0.02, 0.03), 1e-12));
  EXPECT_THROW(LoadMesh(path, 0.0), InputError);
  EXPECT_THROW(LoadMesh(path, -1.0), InputError);
}

// Assimp's OBJ reader splits a group at a material change; the pieces are one part again.
TEST_F(MeshIoTest, ObjGroupSplitByMaterialStaysOnePart) {
  const std::string obj = R"(# unit cube in one group, two materials
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
g cube
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
usemtl red
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
)";
  const Mesh loaded = LoadMesh(Write("cube.obj", obj));
  ASSERT_EQ(loaded.parts.size(), 1u);
  EXPECT_EQ(loaded.parts[0].name, "cube");
  EXPECT_EQ(loaded.parts[0].vertices.size(), 8u);
  EXPECT_TRUE(IsClosed(loaded.parts[0]));
  EXPECT_NEAR(Volume(loaded.parts[0]), 1.0, 1e-12);
}

// STL repeats each vertex per facet; the loader merges them so the cube is closed.
TEST_F(MeshIoTest, LoadsAsciiStl) {
  const Mesh loaded = LoadMesh(Write("cube.stl", CubeStl()), 2.0);
  ASSERT_EQ(loaded.parts.size(), 1u);
  EXPECT_EQ(loaded.parts[0].vertices.size(), 8u);
  EXPECT_EQ(loaded.parts[0].triangles.size(), 12u);
  EXPECT_TRUE(IsClosed(loaded.parts[0]));
  EXPECT_NEAR(Volume(loaded.parts[0]), 8.0, 1e-12);  // scaled by 2: 2^3
}

TEST_F(MeshIoTest, LoadsAsciiPly) {
  const Mesh loaded = LoadMesh(Write("cube.ply", kCubePly));
  ASSERT_EQ(loaded.parts.size(), 1u);
  EXPECT_EQ(loaded.parts[0].vertices.size(), 8u);
  EXPECT_EQ(loaded.parts[0].triangles.size(), 12u);
  EXPECT_TRUE(IsClosed(loaded.parts[0]));
  EXPECT_NEAR(Volume(loaded.parts[0]), 1.0, 1e-12);  // positive: the file's winding kept
}

// LoadMesh(path) throws an InputError naming `path` (and saying `message`, when given).
void ExpectInputErrorNaming(const std::string& path, const std::string& message = "") {
  try {
    LoadMesh(path);
    FAIL() << "expected InputError for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST_F(MeshIoTest, MissingFileNamesThePath) { ExpectInputErrorNaming(Path("no_such_mesh.obj")); }

TEST_F(MeshIoTest, ObjWithoutTrianglesIsAnError) {
  ExpectInputErrorNaming(Write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  ExpectInputErrorNaming(Write("empty.obj", ""));
}

TEST_F(MeshIoTest, GarbageFilesAreErrors) {
  std::string bytes;
  for (int i = 0; i < 3000; ++i) bytes += static_cast<char>((i * 7919 + 13) % 256);
  ExpectInputErrorNaming(Write("garbage.obj", bytes));
  ExpectInputErrorNaming(Write("garbage.stl", bytes));
  ExpectInputErrorNaming(Write("garbage.ply", "this is not a mesh\n"));
  ExpectInputErrorNaming(Write("garbage.xyz123", "neither is this\n"));
}

// assimp sizes its arrays by the first 'vertex' and the first 'face' element and writes a later
// one's entries past their end: a second one is refused, naming both lines. A line may also end
// at '\r' (the second file's 'element vertex 4' is on line 7 of assimp's reading).
TEST_F(MeshIoTest, PlyWithASecondVertexOrFaceElementIsRefused) {
  std::string two_vertex = kCubePly;
  two_vertex.insert(two_vertex.find("end_header"), "element vertex 4\nproperty float x\n");
  ExpectInputErrorNaming(Write("two_vertex.ply", two_vertex),
                         "line 9 declares a second 'vertex' element (the first is on line 3)");
  std::string strips = kCubePly;
  strips.replace(strips.find("end_header"), 0, "element tristrips 1\rproperty list int int vertex_indices\n");
  ExpectInputErrorNaming(Write("face_and_strips.ply", strips));
  std::string cr = kCubePly;
  cr.replace(cr.find("\nelement face"), 1, "\relement vertex 4\r");
  ExpectInputErrorNaming(Write("cr.ply", cr));
  // One of each still loads.
  EXPECT_EQ(LoadMesh(Write("cube_again.ply", kCubePly)).parts.size(), 1u);
}

// A PLY header outside the format's grammar is refused before assimp reads it, naming the line.
TEST_F(MeshIoTest, PlyHeaderOutsideTheGrammarIsRefused) {
  auto expect = [&](const std::string& from, const std::string& to, const std::string& message) {
    std::string text = kCubePly;
    text.replace(text.find(from), from.size(), to);
    ExpectInputErrorNaming(Write("bad.ply", text), message);
  };
  expect("format ascii 1.0", "format binary_little_end\xff\xffian 1.0",
         "line 2: a character that is not printable ASCII outside a comment");
  expect("format ascii 1.0", "format ascii 2.0", "line 2: expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  expect("format ascii 1.0\n", "", "line 8: 'end_header' before a 'format' line");
  expect("property float y", "property float64x y", "line 5: expected 'property TYPE NAME'");
  expect("element vertex 8", "elemen tvertex 8", "line 4: a property before any element");
  expect("element vertex 8\n", "property float w\nelement vertex 8\n", "line 3: a property before any element");
  expect("element face 6", "element face six", "line 7: expected 'element NAME COUNT'");
  expect("end_header", "end_header here", "line 9: 'end_header' must stand alone");
  // Comments, object information and blank lines are passed over.
  std::string commented = kCubePly;
  commented.insert(commented.find("element"), "comment made by hand \xff\nobj_info x\n\t \n");
  EXPECT_EQ(LoadMesh(Write("commented.ply", commented)).parts[0].triangles.size(), 12u);
  expect("format ascii 1.0", "Created by hand\nformat ascii 1.0", "line 2: 'Created' before the 'format' line");
  ExpectInputErrorNaming(Write("no_elements.ply", "ply\nformat ascii 1.0\nCreated by hand\nend_header\n0 0 0\n"),
                         "PLY header line 4: 'end_header' before a 'vertex' element");
  expect("format ascii 1.0", "format ascii 1.0\nCreated by \x01", "line 3: a character that is not printable");
}

// Lines assimp passes over are read, as Blender's "Created by ..." in assimp's own Wuson.ply;
// between an element's properties, where assimp ends the element's property list (its later
// properties then belong to nothing and the mesh comes out empty), they are refused, naming both.
TEST_F(MeshIoTest, PlyHeaderWithOtherLinesIsReadUnlessTheySplitAnElement) {
  std::string wuson = kCubePly;
  wuson.insert(wuson.find("element vertex"), "Created by Blender3D 247 - www.blender.org, source file: \n");
  wuson.insert(wuson.find("element face"), "obj_info made 2009\nelementary 3\n");
  wuson.insert(wuson.find("end_header"), "Exported with care\n\ncomment last\n");
  const Mesh mesh = LoadMesh(Write("wuson_like.ply", wuson));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(mesh.parts[0].triangles.size(), 12u);
  auto expect = [&](const std::string& before, const std::string& line, const std::string& message) {
    std::string text = kCubePly;
    text.insert(text.find(before), line);
    ExpectInputErrorNaming(Write("split.ply", text), message);
  };
  expect("property float y", "Created by me\n",
         "PLY header line 6: a property of element 'vertex' after line 5 ('Created'): assimp ends an element's "
         "properties at any other line");
  expect("property list", "comment here\n", "line 9: a property of element 'face' after line 8 ('comment')");
  expect("property float z", "  \t\n", "line 7: a property of element 'vertex' after line 6 (blank)");
}

// A face index beyond the vertices is named with its face, its line where the format has lines,
// and the file's vertex count, in every format with indices; an STL facet without three vertices
// likewise (assimp would refuse the OBJ and STL files without saying where, and read the OFF file
// with the index replaced by the last vertex's).
TEST_F(MeshIoTest, FaceIndexBeyondTheVerticesIsNamed) {
  const std::string vertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  ExpectInputErrorNaming(Write("far.obj", vertices + "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 12\n"),
                         "far.obj:12: cannot read mesh: face 4 refers to vertex 12 but the file has 8 vertices (1 to 8)");
  ExpectInputErrorNaming(Write("zero.obj", vertices + "f 0 1 2\n"), "zero.obj:9: cannot read mesh: face 1 refers to vertex 0");
  ExpectInputErrorNaming(Write("back.obj", "v 0 0 0\nv 1 0 0\nf 1 2 -3\nv 0 1 0\n"),
                         "back.obj:3: cannot read mesh: face 1 refers to vertex -3, 3 back, but only 2 vertices precede it");
  ExpectInputErrorNaming(Write("slashes.obj", vertices + "vt 0 0\nf 1/1 2/1 9/1\n"), "face 1 refers to vertex 9");
  std::string off = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 3 7 6 12\n4 0 4 7 3\n4 1 2 6 5\n";
  ExpectInputErrorNaming(Write("far.off", off),
                         "far.off:14: cannot read mesh: face 4 refers to vertex 12 but the file has 8 vertices (0 to 7)");
  std::string ply = kCubePly;
  ply.replace(ply.find("4 3 7 6 2"), 9, "4 3 7 6 8");
  ExpectInputErrorNaming(Write("far.ply", ply),
                         "far.ply: cannot read mesh: face 4 refers to vertex 8 but the file has 8 vertices (0 to 7)");
  std::string stl = CubeStl();
  const size_t loop = stl.find("endloop", stl.find("endloop") + 1);
  stl.insert(loop, "vertex 1 1 1\n");  // the second facet: four vertices
  ExpectInputErrorNaming(Write("four.stl", stl), "four.stl:15: cannot read mesh: facet 2 has 4 vertices; an STL facet has 3");
  std::string short_stl = CubeStl();
  short_stl.erase(short_stl.find("vertex"), short_stl.find('\n', short_stl.find("vertex")) - short_stl.find("vertex") + 1);
  ExpectInputErrorNaming(Write("two.stl", short_stl), "two.stl:6: cannot read mesh: facet 1 has 2 vertices");
  // In range, and an OBJ index from the end: read.
  EXPECT_EQ(LoadMesh(Write("fine.obj", vertices + "f 1 3 2\nf -1 -2 -3\n")).parts[0].triangles.size(), 2u);
}

TEST_F(MeshIoTest, WriteCreatesMissingDirectories) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(1, 1, 1)));
  const std::string path = Path("no/such/dir/box.obj");
  WriteObj(mesh, path);
  EXPECT_EQ(LoadMesh(path).parts.size(), 1u);
}

// A failed write is the program's failure, not bad input: std::runtime_error naming the path,
// and nothing left behind.
TEST_F(MeshIoTest, WriteFailureIsRuntimeErrorNamingPath) {
  Mesh mesh;
  mesh.parts.push_back(MakeBoxPart(Vec3(1, 1, 1)));
  const std::string blocker = Path("a_file");
  std::ofstream(blocker) << "not a directory\n";
  const std::string path = blocker + "/box.obj";
  try {
    WriteObj(mesh, path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    FAIL() << "InputError: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// The exact text: header comment lines, then per part `g`, `v` (shortest round-trip digits)
// and `f` lines with 1-based indices global to the file.
TEST_F(MeshIoTest, ObjTextIsExact) {
  Mesh mesh;
  MeshPart a;
  a.name = "first part";
  a.vertices = {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 1.0 / 3.0, -2.5)};
  a.triangles = {Eigen::Vector3i(0, 1, 2)};
  MeshPart b;
  b.vertices = {Vec3(1, 1, 1), Vec3(2, 1, 1), Vec3(1, 2, 1)};
  b.triangles = {Eigen::Vector3i(0, 2, 1)};
  mesh.parts = {a, b};
  const std::string path = Path("exact.obj");
  WriteObj(mesh, path, "line one\nline two");
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text,
            "# line one\n# line two\n"
            "g first_part\nv 0 0 0\nv 0.1 0 0\nv 0 0.3333333333333333 -2.5\nf 1 2 3\n"
            "g part1\nv 1 1 1\nv 2 1 1\nv 1 2 1\nf 4 6 5\n");
}

std::string DataPath(const std::string& name) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/meshes/" + name;
}

// A 20 x 30 x 40 mm box in millimetres: with scale 0.001 it is 24e-6 m^3.
TEST(MeshIoDataTest, LoadsStlInMillimetresWithScale) {
  const Mesh mesh = LoadMesh(DataPath("box_20x30x40_mm.stl"), 0.001);
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_TRUE(ComputeBoundingBox(mesh).Size().isApprox(Vec3(0.02, 0.03, 0.04), 1e-7));
  const MassProperties props = ComputeMassProperties(mesh, 0.1, "box");
  EXPECT_NEAR(props.volume, 24e-6, 1e-12);
  EXPECT_TRUE(props.com.isApprox(Vec3(0.01, 0.015, 0.02), 1e-6));
}

// An OBJ without groups is one part, closed but not convex (the L of three unit cubes).
TEST(MeshIoDataTest, LoadsUngroupedNonConvexObj) {
  const Mesh mesh = LoadMesh(DataPath("l_shape_ungrouped.obj"));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_FALSE(mesh.parts[0].name.empty());
  EXPECT_TRUE(IsClosed(mesh.parts[0]));
  EXPECT_FALSE(IsConvex(mesh.parts[0]));
  EXPECT_NEAR(ComputeMassProperties(mesh, 3.0, "L").volume, 3.0, 1e-12);
}

}  // namespace
}  // namespace graspsim
