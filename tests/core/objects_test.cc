// The five committed test objects (scenes/objects/*.obj, written by tools/make_objects): they
// load, have the bounding boxes of docs/design.md section 4, closed convex parts that touch but do not overlap, and
// well-defined mass properties.
#include <gtest/gtest.h>

#include <unistd.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/mesh.h"
#include "core/mesh_io.h"

namespace graspsim {
namespace {

struct ObjectSpec {
  const char* name;
  Vec3 size_mm;  // docs/design.md section 4
  double mass;   // kg
};

const ObjectSpec kObjects[] = {
    {"mug", Vec3(133, 100, 105), 0.200},   {"glass", Vec3(104, 104, 184), 0.200},
    {"flask", Vec3(136, 136, 207), 0.300}, {"phone", Vec3(57, 52, 203), 0.500},
    {"plane", Vec3(431, 358, 114), 0.750},
};

// The single-surface objects make_objects also writes (checked in surface_objects_test.cc).
const char* const kSurfaceObjects[] = {"cup_surface", "mug_surface", "bottle_surface"};

std::string ObjectPath(const std::string& name) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/scenes/objects/" + name + ".obj";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Projection interval of a part's vertices on `axis`.
std::pair<double, double> Project(const MeshPart& part, const Vec3& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& v : part.vertices) {
    lo = std::min(lo, axis.dot(v));
    hi = std::max(hi, axis.dot(v));
  }
  return {lo, hi};
}

std::vector<Vec3> FaceNormals(const MeshPart& part) {
  std::vector<Vec3> normals;
  for (const Eigen::Vector3i& t : part.triangles) {
    const Vec3 n = (part.vertices[t[1]] - part.vertices[t[0]])
                       .cross(part.vertices[t[2]] - part.vertices[t[0]]);
    if (n.norm() > 1e-12) normals.push_back(n.normalized());
  }
  return normals;
}

std::vector<Vec3> EdgeDirections(const MeshPart& part) {
  std::vector<Vec3> edges;
  for (const Eigen::Vector3i& t : part.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = part.vertices[t[(k + 1) % 3]] - part.vertices[t[k]];
      if (e.norm() > 1e-9) edges.push_back(e.normalized());
    }
  }
  return edges;
}

// Separating-axis test for two convex polyhedra: their interiors are disjoint iff some face
// normal of either, or some cross product of an edge of each, separates their projections.
// `tolerance` (m) lets touching parts (shared faces) count as separated.
bool InteriorsDisjoint(const MeshPart& a, const MeshPart& b, double tolerance) {
  std::vector<Vec3> axes = FaceNormals(a);
  const std::vector<Vec3> nb = FaceNormals(b);
  axes.insert(axes.end(), nb.begin(), nb.end());
  for (const Vec3& ea : EdgeDirections(a)) {
    for (const Vec3& eb : EdgeDirections(b)) {
      const Vec3 c = ea.cross(eb);
      if (c.norm() > 1e-6) axes.push_back(c.normalized());
    }
  }
  for (const Vec3& axis : axes) {
    const auto [alo, ahi] = Project(a, axis);
    const auto [blo, bhi] = Project(b, axis);
    if (ahi <= blo + tolerance || bhi <= alo + tolerance) return true;
  }
  return false;
}

bool BoxesOverlap(const BoundingBox& a, const BoundingBox& b) {
  return (a.min.array() < b.max.array()).all() && (b.min.array() < a.max.array()).all();
}

MeshPart BoxAt(const Vec3& centre, const Vec3& size) {
  MeshPart part = MakeBoxPart(size);
  for (Vec3& v : part.vertices) v += centre;
  return part;
}

// The overlap check itself: unit cubes overlapping by 0.5, touching face to face, touching
// edge to face after a 45 deg turn, and a tilted cube pushed into it.
TEST(OverlapCheckTest, SeparatesTouchingAndCatchesOverlap) {
  const MeshPart a = BoxAt(Vec3::Zero(), Vec3(1, 1, 1));
  EXPECT_FALSE(InteriorsDisjoint(a, BoxAt(Vec3(0.5, 0, 0), Vec3(1, 1, 1)), 1e-9));
  EXPECT_TRUE(InteriorsDisjoint(a, BoxAt(Vec3(1, 0, 0), Vec3(1, 1, 1)), 1e-9));
  MeshPart turned = MakeBoxPart(Vec3(1, 1, 1));
  Mesh mesh;
  mesh.parts.push_back(turned);
  // Turned 45 deg about z and moved so its edge meets a's +x face: touching only.
  TransformMesh(PoseFromXyzRpy(Vec3(0.5 + std::sqrt(0.5), 0, 0), Vec3(0, 0, kPi / 4)), 1.0, &mesh);
  EXPECT_TRUE(InteriorsDisjoint(a, mesh.parts[0], 1e-9));
  // Turned about all three axes, its leading edge about 0.3 deep inside a: overlapping.
  mesh.parts[0] = turned;
  TransformMesh(PoseFromXyzRpy(Vec3(1.05, 0, 0), Vec3(0.2, 0.1, kPi / 4)), 1.0, &mesh);
  EXPECT_FALSE(InteriorsDisjoint(a, mesh.parts[0], 1e-9));
}

class ObjectsTest : public ::testing::TestWithParam<ObjectSpec> {};

TEST_P(ObjectsTest, LoadsWithDesignBoundingBox) {
  const ObjectSpec& spec = GetParam();
  const Mesh mesh = LoadMesh(ObjectPath(spec.name));
  ASSERT_FALSE(mesh.Empty());
  const Vec3 size_mm = ComputeBoundingBox(mesh).Size() * 1000.0;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(size_mm[k], spec.size_mm[k], 2.0) << "axis " << k;
  // The origin is on the bottom face (z min = 0) and inside the box's footprint.
  const BoundingBox box = ComputeBoundingBox(mesh);
  EXPECT_NEAR(box.min.z(), 0.0, 1e-6);
  EXPECT_LE(box.min.x(), 0.0);
  EXPECT_GE(box.max.x(), 0.0);
  EXPECT_LE(box.min.y(), 0.0);
  EXPECT_GE(box.max.y(), 0.0);
}

TEST_P(ObjectsTest, PartsAreClosedConvexAndNamed) {
  const ObjectSpec& spec = GetParam();
  const Mesh mesh = LoadMesh(ObjectPath(spec.name));
  std::set<std::string> names;
  for (const MeshPart& part : mesh.parts) {
    EXPECT_TRUE(IsClosed(part)) << spec.name << " part " << part.name;
    EXPECT_TRUE(IsConvex(part)) << spec.name << " part " << part.name;
    EXPECT_FALSE(part.name.empty());
    EXPECT_TRUE(names.insert(part.name).second) << "duplicate part name " << part.name;
  }
}

// Touching is allowed (shared faces, 1 um tolerance: assimp reads coordinates as float),
// overlapping is not: the mass properties are then the sum of the parts'.
TEST_P(ObjectsTest, PartsDoNotOverlap) {
  const ObjectSpec& spec = GetParam();
  const Mesh mesh = LoadMesh(ObjectPath(spec.name));
  std::vector<BoundingBox> boxes;
  for (const MeshPart& part : mesh.parts) boxes.push_back(ComputeBoundingBox(part));
  for (size_t i = 0; i < mesh.parts.size(); ++i) {
    for (size_t j = i + 1; j < mesh.parts.size(); ++j) {
      if (!BoxesOverlap(boxes[i], boxes[j])) continue;
      EXPECT_TRUE(InteriorsDisjoint(mesh.parts[i], mesh.parts[j], 1e-6))
          << spec.name << ": " << mesh.parts[i].name << " overlaps " << mesh.parts[j].name;
    }
  }
}

TEST_P(ObjectsTest, MassPropertiesAreSane) {
  const ObjectSpec& spec = GetParam();
  const std::string path = ObjectPath(spec.name);
  const Mesh mesh = LoadMesh(path);
  const MassProperties props = ComputeMassProperties(mesh, spec.mass, path);
  EXPECT_DOUBLE_EQ(props.mass, spec.mass);
  EXPECT_GT(props.volume, 0.0);
  // A solid cannot exceed its bounding box.
  const BoundingBox box = ComputeBoundingBox(mesh);
  EXPECT_LT(props.volume, box.Size().prod());
  EXPECT_TRUE((props.com.array() > box.min.array()).all()) << props.com.transpose();
  EXPECT_TRUE((props.com.array() < box.max.array()).all()) << props.com.transpose();
  // The inertia is symmetric positive definite and obeys the triangle inequality
  // I_a + I_b >= I_c for its principal moments.
  EXPECT_TRUE(props.inertia.isApprox(props.inertia.transpose(), 1e-12));
  const Vec3 principal = Eigen::SelfAdjointEigenSolver<Mat3>(props.inertia).eigenvalues();
  EXPECT_GT(principal.minCoeff(), 0.0);
  EXPECT_GE(principal[0] + principal[1], principal[2] * (1 - 1e-9));
  // The paper's rho: from the com to the farthest vertex, at most the box's diagonal.
  const double rho = MaxVertexDistance(mesh, props.com);
  EXPECT_GT(rho, 0.5 * box.Size().maxCoeff());
  EXPECT_LT(rho, box.Size().norm());
}

// Every part shares the object's density: each part's mass is its share of the volume,
// so the sum of per-part inertias about the common com equals the whole's.
TEST_P(ObjectsTest, PartsSumToTheWhole) {
  const ObjectSpec& spec = GetParam();
  const std::string path = ObjectPath(spec.name);
  const Mesh mesh = LoadMesh(path);
  const MassProperties whole = ComputeMassProperties(mesh, spec.mass, path);
  double mass_sum = 0.0;
  Mat3 inertia_sum = Mat3::Zero();
  for (const MeshPart& part : mesh.parts) {
    Mesh single;
    single.parts.push_back(part);
    double volume;
    Vec3 first;
    Mat3 second;
    PartMoments(part, &volume, &first, &second);
    const double m = spec.mass * volume / whole.volume;
    const MassProperties p = ComputeMassProperties(single, m, path);
    const Vec3 d = p.com - whole.com;  // parallel axis theorem
    inertia_sum += p.inertia + m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    mass_sum += m;
  }
  EXPECT_NEAR(mass_sum, spec.mass, 1e-12);
  EXPECT_TRUE(inertia_sum.isApprox(whole.inertia, 1e-9));
}

// Re-running the generator reproduces the committed files byte for byte, the five and the
// single-surface objects. Skipped when make_objects has not been built; after changing the
// generator, rebuild and re-run it.
TEST(ObjectsGeneratorTest, CommittedFilesAreUpToDate) {
  namespace fs = std::filesystem;
  std::string tool;
  for (const char* candidate : {"/tools/make_objects", "/make_objects"}) {
    if (fs::exists(std::string(GRASPSIM_BINARY_DIR) + candidate)) {
      tool = std::string(GRASPSIM_BINARY_DIR) + candidate;
      break;
    }
  }
  if (tool.empty()) GTEST_SKIP() << "make_objects not built in " << GRASPSIM_BINARY_DIR;
  const fs::path out = fs::temp_directory_path() / ("graspsim_objects_" + std::to_string(::getpid()));
  fs::create_directories(out);
  const std::string command = "'" + tool + "' --out '" + out.string() + "' 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<std::string> names;
  for (const ObjectSpec& spec : kObjects) names.push_back(spec.name);
  names.insert(names.end(), std::begin(kSurfaceObjects), std::end(kSurfaceObjects));
  for (const std::string& name : names) {
    const std::string written = ReadFile((out / (name + ".obj")).string());
    EXPECT_FALSE(written.empty()) << name << ".obj not written";
    EXPECT_EQ(written, ReadFile(ObjectPath(name)))
        << name << ".obj differs from make_objects' output: re-run tools/make_objects";
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(FiveObjects, ObjectsTest, ::testing::ValuesIn(kObjects),
                         [](const ::testing::TestParamInfo<ObjectSpec>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace graspsim
