// Convex decomposition (HACD) of closed surfaces: a box, an L-shaped block, the disk cache, threads,
// options, and the deviation measure on hand-made hull sets.
#include "core/convex_decomposition.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"
#include "tests/core/test_util.h"
#include "tests/core/voxel_surface.h"

namespace graspsim {
namespace {

using test::LShape;
using test::TempDir;
using test::VoxelSurface;

bool InsideHull(const MeshPart& hull, const Vec3& p, double tolerance) {
  for (const Eigen::Vector3i& t : hull.triangles) {
    const Vec3& a = hull.vertices[t[0]];
    const Vec3 n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    if (n.dot(p - a) > tolerance) return false;
  }
  return true;
}

bool InsideAny(const std::vector<MeshPart>& hulls, const Vec3& p, double tolerance = 0.0) {
  for (const MeshPart& h : hulls)
    if (InsideHull(h, p, tolerance)) return true;
  return false;
}

void ExpectSameHulls(const Decomposition& a, const Decomposition& b) {
  ASSERT_EQ(a.hulls.size(), b.hulls.size());
  EXPECT_EQ(a.deviation, b.deviation);
  EXPECT_EQ(a.flat_thickened, b.flat_thickened);
  EXPECT_EQ(a.flat_dropped, b.flat_dropped);
  for (size_t i = 0; i < a.hulls.size(); ++i) {
    ASSERT_EQ(a.hulls[i].vertices.size(), b.hulls[i].vertices.size()) << "hull " << i;
    ASSERT_EQ(a.hulls[i].triangles.size(), b.hulls[i].triangles.size()) << "hull " << i;
    for (size_t v = 0; v < a.hulls[i].vertices.size(); ++v)
      EXPECT_EQ(a.hulls[i].vertices[v], b.hulls[i].vertices[v]) << "hull " << i << " vertex " << v;
    for (size_t t = 0; t < a.hulls[i].triangles.size(); ++t)
      EXPECT_EQ(a.hulls[i].triangles[t], b.hulls[i].triangles[t]) << "hull " << i << " triangle " << t;
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteFile(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
}

// ------------------------------------------------------------------------------------------------

TEST(ConvexDecompositionTest, BoxIsItsOwnDecomposition) {
  // A 40 x 30 x 20 mm box in 10 mm cells (48 triangles), corner at the origin.
  std::set<std::array<int, 3>> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) cells.insert({i, j, k});
  const MeshPart box = VoxelSurface(cells, 0.010, "box");
  ASSERT_TRUE(IsClosed(box));
  const Decomposition d = DecomposeConvex(box, DecompositionOptions{}, "box.obj");
  ASSERT_FALSE(d.hulls.empty());
  EXPECT_FALSE(d.from_cache);
  EXPECT_LT(d.deviation, 1e-9);
  for (const MeshPart& h : d.hulls) {
    EXPECT_TRUE(IsClosed(h)) << h.name;
    EXPECT_TRUE(IsConvex(h, 1e-9)) << h.name;
    for (const Vec3& v : h.vertices) {  // inside the box
      EXPECT_GE(v.minCoeff(), -1e-9) << h.name;
      EXPECT_LE(v.x(), 0.040 + 1e-9);
      EXPECT_LE(v.y(), 0.030 + 1e-9);
      EXPECT_LE(v.z(), 0.020 + 1e-9);
    }
  }
  // ... and covering it: every point of a 2 mm grid strictly inside is in some part.
  for (double x = 0.001; x < 0.040; x += 0.002)
    for (double y = 0.001; y < 0.030; y += 0.002)
      for (double z = 0.001; z < 0.020; z += 0.002)
        ASSERT_TRUE(InsideAny(d.hulls, Vec3(x, y, z), 1e-12)) << x << " " << y << " " << z;
}

TEST(ConvexDecompositionTest, LShapeSplitsAtTheNotch) {
  const MeshPart l = LShape();
  ASSERT_TRUE(IsClosed(l));
  ASSERT_NEAR(PartVolume(l), 7e-6, 1e-15);
  const Decomposition d = DecomposeConvex(l, DecompositionOptions{}, "l.obj");
  ASSERT_GE(d.hulls.size(), 2u);
  double volume = 0.0;
  for (const MeshPart& h : d.hulls) {
    EXPECT_TRUE(IsClosed(h)) << h.name;
    EXPECT_TRUE(IsConvex(h, 1e-9)) << h.name;
    EXPECT_GT(PartVolume(h), 0.0) << h.name;
    volume += PartVolume(h);
  }
  EXPECT_LT(d.deviation, 1e-3);
  EXPECT_NEAR(volume, 7e-6, 0.7e-6);
  // The notch stays free: (25, 25, 5) mm lies 15 mm from both bars (the L's hull would hold it,
  // its slanted face being x + y = 50 mm); the bars' middles are covered.
  EXPECT_FALSE(InsideAny(d.hulls, Vec3(0.025, 0.025, 0.005)));
  EXPECT_FALSE(InsideAny(d.hulls, Vec3(0.015, 0.015, 0.005)));
  EXPECT_TRUE(InsideAny(d.hulls, Vec3(0.030, 0.005, 0.005)));
  EXPECT_TRUE(InsideAny(d.hulls, Vec3(0.005, 0.030, 0.005)));
  EXPECT_TRUE(InsideAny(d.hulls, Vec3(0.005, 0.005, 0.005)));
}

TEST(ConvexDecompositionTest, FlatFloorIsThickenedInward) {
  // A 30 x 30 x 10 mm tray with a 20 x 20 x 5 mm pocket (5 mm cells): HACD leaves the pocket's
  // floor (z = 5 mm) as flat patches. Each is thickened downward, into the solid, by HACD's
  // tolerance 20 / 2000 of the box diagonal sqrt(30^2 + 30^2 + 10^2) = 43.59 mm, i.e. 0.4359 mm
  // (less than half the 5 mm to the bottom face behind it).
  std::set<std::array<int, 3>> cells;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      cells.insert({i, j, 0});
      if (i == 0 || j == 0 || i == 5 || j == 5) cells.insert({i, j, 1});
    }
  const MeshPart tray = VoxelSurface(cells, 0.005, "tray");
  ASSERT_TRUE(IsClosed(tray));
  const Decomposition d = DecomposeConvex(tray, DecompositionOptions{}, "tray.obj");
  EXPECT_GE(d.flat_thickened, 1);
  const double thickness = 0.01 * std::sqrt(0.03 * 0.03 + 0.03 * 0.03 + 0.01 * 0.01);
  int floor_slabs = 0;
  for (const MeshPart& h : d.hulls) {
    EXPECT_TRUE(IsClosed(h)) << h.name;
    BoundingBox box = ComputeBoundingBox(h);
    if (box.max.z() == 0.005 && box.min.z() > 0.004) {  // a slab under the pocket's floor
      ++floor_slabs;
      EXPECT_NEAR(box.min.z(), 0.005 - thickness, 1e-12) << h.name;
      EXPECT_GE(box.min.x(), 0.005 - 1e-12);
      EXPECT_LE(box.max.x(), 0.025 + 1e-12);
    }
  }
  EXPECT_GE(floor_slabs, 1);
  // The floor's middle is covered just below it, the pocket above it is free.
  EXPECT_TRUE(InsideAny(d.hulls, Vec3(0.015, 0.015, 0.0048)));
  EXPECT_FALSE(InsideAny(d.hulls, Vec3(0.015, 0.015, 0.0052)));
  EXPECT_LT(d.deviation, 1e-9);
}

TEST(ConvexDecompositionTest, HullNamesFollowTheSurface) {
  const Decomposition d = DecomposeConvex(LShape(), DecompositionOptions{}, "l.obj");
  ASSERT_GE(d.hulls.size(), 2u);
  EXPECT_EQ(d.hulls[0].name, "l_shape_hull_0");
  EXPECT_EQ(d.hulls[1].name, "l_shape_hull_1");
}

// ------------------------------------------------------------------------------------------------
// Deviation, on hull sets made by hand.

MeshPart BoxAt(const Vec3& size, const Vec3& centre) {
  MeshPart b = MakeBoxPart(size);
  for (Vec3& v : b.vertices) v += centre;
  return b;
}

MeshPart Points(const std::vector<Vec3>& points) {
  MeshPart p;
  p.vertices = points;
  return p;
}

TEST(UnionSurfaceDeviationTest, HandWorkedDistances) {
  const MeshPart box = MakeBoxPart(Vec3(0.040, 0.030, 0.020));  // half sizes 20, 15, 10 mm
  EXPECT_LT(UnionSurfaceDeviation(box, {box}), 1e-15);
  // The same box as two halves (x < 0, x > 0): the surface is the union's; the vertices lie on it.
  EXPECT_LT(UnionSurfaceDeviation(box, {BoxAt(Vec3(0.020, 0.030, 0.020), Vec3(-0.010, 0, 0)),
                                        BoxAt(Vec3(0.020, 0.030, 0.020), Vec3(0.010, 0, 0))}),
            1e-15);
  // Half the height: every corner (z = +-10 mm) is 5 mm from the top or bottom face (z = +-5).
  EXPECT_NEAR(UnionSurfaceDeviation(box, {MakeBoxPart(Vec3(0.040, 0.030, 0.010))}), 0.005, 1e-15);
  // Inside: a 10 mm cube's corners (+-5 mm) are 15 mm below the 40 mm cube's faces (+-20 mm).
  EXPECT_NEAR(UnionSurfaceDeviation(MakeBoxPart(Vec3(0.010, 0.010, 0.010)), {MakeBoxPart(Vec3(0.040, 0.040, 0.040))}),
              0.015, 1e-15);
  // Outside, nearest to an edge: (30, 25, 0) mm to the edge x = 20, y = 15: sqrt(10^2 + 10^2) mm.
  EXPECT_NEAR(UnionSurfaceDeviation(Points({Vec3(0.030, 0.025, 0.0)}), {box}), std::sqrt(2.0) * 0.010, 1e-15);
  // Outside, nearest to a corner: (23, 19, 22) mm to (20, 15, 10): sqrt(9 + 16 + 144) = 13 mm.
  EXPECT_NEAR(UnionSurfaceDeviation(Points({Vec3(0.023, 0.019, 0.022)}), {box}), 0.013, 1e-15);
  // The nearest of two hulls counts: 13 mm from the first, 3 mm from a box beside it (x 26..46 mm).
  EXPECT_NEAR(UnionSurfaceDeviation(Points({Vec3(0.023, 0.019, 0.022)}),
                                    {box, BoxAt(Vec3(0.020, 0.040, 0.046), Vec3(0.036, 0, 0))}),
              0.003, 1e-15);
  // Inside two hulls: the deeper one counts. (0, 0, 0) is 10 mm deep in `box`, 20 mm in the cube.
  EXPECT_NEAR(UnionSurfaceDeviation(Points({Vec3::Zero()}), {box, MakeBoxPart(Vec3(0.040, 0.040, 0.040))}), 0.020,
              1e-15);
}

// ------------------------------------------------------------------------------------------------
// The cache.

// FNV-1a 64 written out again from its definition; checked on the published test vector.
std::uint64_t Fnv(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

template <typename T>
void Append(std::string* s, const T& v) {
  s->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

TEST(DecompositionCacheTest, KeyIsFnv1aOfTheDocumentedBytes) {
  ASSERT_EQ(Fnv("a"), 0xaf63dc4c8601ec8cull);  // FNV-1a 64 of "a"
  const MeshPart box = MakeBoxPart(Vec3(0.04, 0.03, 0.02));
  DecompositionOptions options;
  std::string bytes;
  Append(&bytes, static_cast<std::uint64_t>(box.vertices.size()));
  Append(&bytes, static_cast<std::uint64_t>(box.triangles.size()));
  for (const Vec3& v : box.vertices)
    for (int k = 0; k < 3; ++k) Append(&bytes, v[k]);
  for (const Eigen::Vector3i& t : box.triangles)
    for (int k = 0; k < 3; ++k) Append(&bytes, static_cast<std::int32_t>(t[k]));
  Append(&bytes, options.concavity);
  Append(&bytes, static_cast<std::int32_t>(options.min_clusters));
  Append(&bytes, static_cast<std::int32_t>(options.max_vertices_per_hull));
  Append(&bytes, static_cast<std::uint8_t>(1));  // extra distance points
  Append(&bytes, static_cast<std::uint8_t>(1));  // face points
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(Fnv(bytes)));
  EXPECT_EQ(DecompositionCacheKey(box, options), hex);
  options.cache_dir = "/some/where";
  EXPECT_EQ(DecompositionCacheKey(box, options), hex);  // the folder is not part of the key
  EXPECT_EQ(DecompositionCachePath(box, options), std::string("/some/where/") + hex + ".decomp");
}

TEST(DecompositionCacheTest, EveryOptionAndTheSurfaceChangeTheKey) {
  const MeshPart l = LShape();
  const DecompositionOptions base;
  const std::string key = DecompositionCacheKey(l, base);
  EXPECT_TRUE(std::regex_match(key, std::regex("[0-9a-f]{16}"))) << key;
  std::set<std::string> keys{key};
  DecompositionOptions o = base;
  o.concavity = 20.000001;
  keys.insert(DecompositionCacheKey(l, o));
  o = base;
  o.min_clusters = 3;
  keys.insert(DecompositionCacheKey(l, o));
  o = base;
  o.max_vertices_per_hull = 999;
  keys.insert(DecompositionCacheKey(l, o));
  o = base;
  o.extra_distance_points = false;
  keys.insert(DecompositionCacheKey(l, o));
  o = base;
  o.face_points = false;
  keys.insert(DecompositionCacheKey(l, o));
  MeshPart moved = l;
  moved.vertices[3].x() += 1e-12;
  keys.insert(DecompositionCacheKey(moved, base));
  MeshPart turned = l;
  std::swap(turned.triangles[0][1], turned.triangles[0][2]);
  keys.insert(DecompositionCacheKey(turned, base));
  EXPECT_EQ(keys.size(), 8u);
  MeshPart renamed = l;
  renamed.name = "other";
  EXPECT_EQ(DecompositionCacheKey(renamed, base), key);
}

TEST(DecompositionCacheTest, SecondCallLoadsTheSameHulls) {
  TempDir dir;
  DecompositionOptions options;
  options.cache_dir = dir.path() + "/cache";  // created on the first write
  const MeshPart l = LShape();
  const Decomposition first = DecomposeConvex(l, options, "l.obj");
  EXPECT_FALSE(first.from_cache);
  const std::string path = DecompositionCachePath(l, options);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const Decomposition second = DecomposeConvex(l, options, "l.obj");
  EXPECT_TRUE(second.from_cache);
  ExpectSameHulls(first, second);
  for (size_t i = 0; i < first.hulls.size(); ++i) EXPECT_EQ(first.hulls[i].name, second.hulls[i].name);
  EXPECT_LT(second.seconds, 0.05);
  // Without a cache folder nothing is read or written, and the result is the same.
  const Decomposition plain = DecomposeConvex(l, DecompositionOptions{}, "l.obj");
  EXPECT_FALSE(plain.from_cache);
  ExpectSameHulls(first, plain);
}

// A damaged cache file is not used: the decomposition is computed again and the file rewritten.
void ExpectRecomputed(const std::string& damage_name, const std::function<std::string(std::string)>& damage) {
  SCOPED_TRACE(damage_name);
  TempDir dir;
  DecompositionOptions options;
  options.cache_dir = dir.path();
  const MeshPart l = LShape();
  const Decomposition first = DecomposeConvex(l, options, "l.obj");
  const std::string path = DecompositionCachePath(l, options);
  const std::string good = ReadFile(path);
  ASSERT_GT(good.size(), 100u);
  WriteFile(path, damage(good));
  ASSERT_NE(ReadFile(path), good);
  const Decomposition again = DecomposeConvex(l, options, "l.obj");
  EXPECT_FALSE(again.from_cache);
  ExpectSameHulls(first, again);
  EXPECT_EQ(ReadFile(path), good);  // rewritten whole
  EXPECT_TRUE(DecomposeConvex(l, options, "l.obj").from_cache);
}

TEST(DecompositionCacheTest, DamagedFilesAreRecomputedAndRewritten) {
  ExpectRecomputed("truncated", [](std::string s) { return s.substr(0, s.size() / 2); });
  ExpectRecomputed("truncated by one byte", [](std::string s) { return s.substr(0, s.size() - 1); });
  ExpectRecomputed("empty", [](std::string) { return std::string(); });
  ExpectRecomputed("byte flipped in the data", [](std::string s) {
    s[s.size() / 2] ^= 0x10;
    return s;
  });
  ExpectRecomputed("byte flipped in the checksum", [](std::string s) {
    s[s.size() - 1] ^= 0x01;
    return s;
  });
  ExpectRecomputed("extra byte", [](std::string s) { return s + '\0'; });
}

TEST(DecompositionCacheTest, AnotherSurfacesFileUnderThisNameIsNotUsed) {
  TempDir dir;
  DecompositionOptions options;
  options.cache_dir = dir.path();
  const MeshPart l = LShape();
  const MeshPart box = MakeBoxPart(Vec3(0.04, 0.03, 0.02));
  DecomposeConvex(box, options, "box.obj");
  // The box's (valid) file under the L's name: its stored key does not match.
  std::filesystem::rename(DecompositionCachePath(box, options), DecompositionCachePath(l, options));
  const Decomposition d = DecomposeConvex(l, options, "l.obj");
  EXPECT_FALSE(d.from_cache);
  EXPECT_GE(d.hulls.size(), 2u);
  EXPECT_TRUE(DecomposeConvex(l, options, "l.obj").from_cache);
}

// ------------------------------------------------------------------------------------------------

TEST(ConvexDecompositionTest, TwoThreadsGiveTheSameResultsAsOneAfterTheOther) {
  const MeshPart l = LShape();
  std::set<std::array<int, 3>> cells;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) cells.insert({i, j, k});
  const MeshPart box = VoxelSurface(cells, 0.010, "box");
  const DecompositionOptions options;
  const Decomposition l_alone = DecomposeConvex(l, options, "l.obj");
  const Decomposition box_alone = DecomposeConvex(box, options, "box.obj");
  Decomposition l_together, box_together, l_again;
  std::thread t1([&] {
    l_together = DecomposeConvex(l, options, "l.obj");
    l_again = DecomposeConvex(l, options, "l.obj");
  });
  std::thread t2([&] { box_together = DecomposeConvex(box, options, "box.obj"); });
  t1.join();
  t2.join();
  ExpectSameHulls(l_alone, l_together);
  ExpectSameHulls(l_alone, l_again);
  ExpectSameHulls(box_alone, box_together);
}

TEST(DecompositionOptionsTest, Validation) {
  std::string error;
  EXPECT_TRUE(DecompositionOptions{}.IsValid(&error)) << error;
  EXPECT_TRUE(error.empty());
  const auto invalid = [](const DecompositionOptions& o, const std::string& names) {
    std::string message;
    EXPECT_FALSE(o.IsValid(&message));
    EXPECT_NE(message.find(names), std::string::npos) << message;
  };
  DecompositionOptions o;
  for (double c : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    o.concavity = c;
    invalid(o, "concavity");
  }
  o = DecompositionOptions{};
  o.min_clusters = 0;
  invalid(o, "min_clusters");
  o.min_clusters = 1;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.max_vertices_per_hull = 3;
  invalid(o, "max_vertices_per_hull");
  o.max_vertices_per_hull = 4;
  EXPECT_TRUE(o.IsValid(nullptr));
  o.concavity = 1e-3;
  EXPECT_TRUE(o.IsValid(nullptr));
  // DecomposeConvex refuses them, naming the file.
  o = DecompositionOptions{};
  o.min_clusters = -2;
  try {
    DecomposeConvex(LShape(), o, "objects/l.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "objects/l.obj");
    EXPECT_NE(std::string(e.what()).find("min_clusters"), std::string::npos) << e.what();
  }
}

void ExpectInputError(const MeshPart& surface, const std::string& words) {
  try {
    DecomposeConvex(surface, DecompositionOptions{}, "objects/bad.obj");
    ADD_FAILURE() << "no error for " << words;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "objects/bad.obj");
    EXPECT_EQ(std::string(e.what()).rfind("objects/bad.obj: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ConvexDecompositionTest, BadSurfacesAreInputErrors) {
  MeshPart bad = LShape();
  bad.triangles[5][1] = static_cast<int>(bad.vertices.size());
  ExpectInputError(bad, "triangle 5");
  bad = LShape();
  bad.vertices[2].y() = std::numeric_limits<double>::quiet_NaN();
  ExpectInputError(bad, "vertex 2");
  bad = LShape();
  bad.triangles[1][2] = bad.triangles[1][0];
  ExpectInputError(bad, "triangle 1");
  bad = LShape();
  bad.triangles.resize(3);
  ExpectInputError(bad, "at least 4");
  // Every vertex on one line: no triangle has an area, no part a volume or a side to grow from.
  MeshPart flat;
  flat.vertices = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.02, 0, 0), Vec3(0.03, 0, 0)};
  flat.triangles = {{0, 1, 2}, {1, 2, 3}, {0, 1, 3}, {0, 2, 3}};
  ExpectInputError(flat, "no part with volume");
}

// A decomposition keeps the shape within 5% of the surface's bounding-box diagonal, or says it did
// not: the warning names the surface, the deviation and the bound.
TEST(DeviationBoundTest, BeyondTheBoundIsWarnedWithBoth) {
  const MeshPart box = MakeBoxPart(Vec3(0.080, 0.060, 0.0));  // diagonal 100 mm
  EXPECT_NEAR(DeviationBound(box), 0.005, 1e-15);
  Decomposition d;
  d.hulls = {box};
  d.deviation = 0.0049;
  EXPECT_EQ(DeviationWarning(d, DeviationBound(box), "glass.iv"), "");
  d.deviation = 0.0477;
  const std::string w = DeviationWarning(d, DeviationBound(box), "glass.iv");
  EXPECT_EQ(w.rfind("glass.iv: the convex decomposition (1 parts, 0 flat parts thickened, 0 dropped) deviates 47.70 mm "
                    "from the surface, beyond the bound 5.00 mm (5% of the bounding-box diagonal)",
                    0),
            0u)
      << w;
}

}  // namespace
}  // namespace graspsim
