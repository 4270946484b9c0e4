// The committed single-surface objects (scenes/objects/*_surface.obj, written by tools/make_objects),
// read with a parser of this file's own: each is one group, one welded closed surface that is a
// manifold, consistently oriented outward, free of self-intersections, with the Euler characteristic
// of its genus, the volume of its profile worked out by hand, and the bounding box of its design.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using V3 = Eigen::Vector3d;
using Tri = std::array<int, 3>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMm3 = 1e-9;  // m^3 per mm^3

struct ObjFile {
  std::vector<V3> vertices;
  std::vector<Tri> triangles;  // 0-based
  std::vector<std::string> groups;
  int objects = 0;            // `o` lines
  int faces_before_group = 0;
  std::vector<std::string> bad_lines;  // anything but comments, v, f (triangles), g, o
};

// A minimal OBJ reader for the files make_objects writes: `v x y z`, `f a b c` with 1-based
// indices (an index may carry /vt/vn), `g name`, `o name`, comments and blank lines.
ObjFile ReadObj(const std::string& path) {
  ObjFile obj;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string kind;
    if (!(words >> kind) || kind[0] == '#') continue;
    if (kind == "v") {
      V3 v;
      if (words >> v.x() >> v.y() >> v.z()) {
        obj.vertices.push_back(v);
        continue;
      }
    } else if (kind == "f") {
      std::vector<int> index;
      std::string word;
      while (words >> word) index.push_back(std::stoi(word.substr(0, word.find('/'))) - 1);
      if (index.size() == 3) {
        obj.triangles.push_back({index[0], index[1], index[2]});
        if (obj.groups.empty()) ++obj.faces_before_group;
        continue;
      }
    } else if (kind == "g") {
      std::string name;
      words >> name;
      obj.groups.push_back(name);
      continue;
    } else if (kind == "o") {
      ++obj.objects;
      continue;
    }
    obj.bad_lines.push_back(line);
  }
  return obj;
}

// k_n = n sin(2 pi / n) / (2 pi): area of the regular n-gon inscribed in a circle over the
// circle's. Every horizontal section of a body revolved in n segments is the n-gon section of
// the body revolved smoothly from the same polyline, so its volume is k_n times that one.
double PolygonFactor(int n) { return n * std::sin(2 * kPi / n) / (2 * kPi); }

// Area of a half disc of radius a inscribed with m equal chords: m triangles of area
// a^2 sin(pi / m) / 2 about the centre.
double HalfDiscChords(double a, int m) { return 0.5 * m * a * a * std::sin(kPi / m); }

struct SurfaceSpec {
  const char* name;
  int euler;            // V - E + F = 2 - 2 genus
  int vertices, triangles;
  V3 box_min_mm, box_max_mm;
  double volume_mm3;           // the smooth solid of the design
  double faceted_volume_mm3;   // the same profile as built: 48 segments around, chords on arcs
};

// Cup: outer radius 40, inner 35, bottom 8; walls up to z = 97.5 and a rim half disc of radius
// 2.5 about r = 37.5 (Pappus: its area times 2 pi 37.5). Profile 35 steps, 48 around: 2 poles and
// 34 rings of 48 vertices; 33 bands of 96 triangles and two fans of 48.
SurfaceSpec Cup() {
  const double walls = kPi * (40.0 * 40.0 * 97.5 - 35.0 * 35.0 * (97.5 - 8.0));
  const double rim = 2 * kPi * 37.5 * (0.5 * kPi * 2.5 * 2.5);
  const double rim_chords = 2 * kPi * 37.5 * HalfDiscChords(2.5, 6);
  return {"cup_surface", 2, 48 * 34 + 2, 96 * 34, V3(-40, -40, 0), V3(40, 40, 100),
          walls + rim, PolygonFactor(48) * (walls + rim_chords)};
}

// Mug: body of outer radius 50, inner 44, bottom 8, walls to z = 102 and a rim half disc of radius
// 3 about r = 47; profile 37 steps. The handle: a tube of section 10 (in xz) by 2h in y,
// h = 50 sin(alpha), alpha = 7.5 deg, made of two straight stubs from the wall out to x = 53 over
// z in [25, 35] and [75, 85], and a half ring of radii 20..30 about (x, z) = (53, 55) in 16 steps.
// A stub reaches from the wall (the circle x = sqrt(50^2 - y^2); as built, its chords from
// (50, 0) to (50 cos alpha, +-h)) to x = 53; integral of sqrt(R^2 - y^2) over [-h, h] is
// R^2 (sin alpha cos alpha + alpha). The half ring is 2h thick: pi 25 (10 2h), as built 16
// trapezoids of area sin(pi / 16) (30^2 - 20^2) / 2. Counts: 36 rings of 48 and 2 poles, less the
// centre vertex of each 2 x 2 quad hole, plus 17 rings of 8 on the tube; 96 x 36 triangles less 2 x 8
// in the holes plus 18 x 16 on the tube.
SurfaceSpec Mug() {
  const double alpha = kPi / 24, R = 50.0, h = R * std::sin(alpha);
  const double walls = kPi * (50.0 * 50.0 * 102.0 - 44.0 * 44.0 * (102.0 - 8.0));
  const double rim = 2 * kPi * 47.0 * (0.5 * kPi * 3.0 * 3.0);
  const double rim_chords = 2 * kPi * 47.0 * HalfDiscChords(3.0, 6);
  const double stubs = 2 * 10.0 * (2 * h * 53.0 - R * R * (std::sin(alpha) * std::cos(alpha) + alpha));
  const double stubs_chords = 2 * 10.0 * (2 * h * 3.0 + h * (R - R * std::cos(alpha)));
  const double ring = kPi * 25.0 * 10.0 * 2 * h;
  const double ring_chords = 16 * 0.5 * std::sin(kPi / 16) * (30.0 * 30.0 - 20.0 * 20.0) * 2 * h;
  return {"mug_surface", 0, 48 * 36 + 2 - 2 + 17 * 8, 96 * 36 - 2 * 8 + 18 * 16, V3(-50, -50, 0),
          V3(83, 50, 105), walls + rim + stubs + ring,
          PolygonFactor(48) * (walls + rim_chords) + stubs_chords + ring_chords};
}

// Bottle: body outer radius 35, inner 31, bottom 6, to z = 150; shoulder frustums over 35 mm,
// outer 35 -> 13, inner 31 -> 9 (pi H (R^2 + R r + r^2) / 3 each); neck 13 / 9 from 185 to 213;
// a rim half disc of radius 2 about r = 11 (4 chords as built). Profile 44 steps.
SurfaceSpec Bottle() {
  auto frustum = [](double h, double a, double b) { return kPi * h * (a * a + a * b + b * b) / 3; };
  const double walls = kPi * (35.0 * 35.0 * 150.0 - 31.0 * 31.0 * (150.0 - 6.0)) +
                       frustum(35.0, 35.0, 13.0) - frustum(35.0, 31.0, 9.0) +
                       kPi * (13.0 * 13.0 - 9.0 * 9.0) * (213.0 - 185.0);
  const double rim = 2 * kPi * 11.0 * (0.5 * kPi * 2.0 * 2.0);
  const double rim_chords = 2 * kPi * 11.0 * HalfDiscChords(2.0, 4);
  return {"bottle_surface", 2, 48 * 43 + 2, 96 * 43, V3(-35, -35, 0), V3(35, 35, 215),
          walls + rim, PolygonFactor(48) * (walls + rim_chords)};
}

void PrintTo(const SurfaceSpec& spec, std::ostream* out) { *out << spec.name; }

std::string ObjectPath(const std::string& name) {
  return std::string(GRASPSIM_SOURCE_DIR) + "/scenes/objects/" + name + ".obj";
}

// Signed volume and first moment by the divergence theorem (tetrahedra from the origin).
void Moments(const ObjFile& obj, double* volume, V3* first) {
  *volume = 0.0;
  *first = V3::Zero();
  for (const Tri& t : obj.triangles) {
    const V3 &a = obj.vertices[t[0]], &b = obj.vertices[t[1]], &c = obj.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    *volume += v;
    *first += v * (a + b + c) / 4.0;
  }
}

// Directed edge -> how often it occurs.
std::map<std::pair<int, int>, int> DirectedEdges(const std::vector<Tri>& triangles) {
  std::map<std::pair<int, int>, int> edges;
  for (const Tri& t : triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  return edges;
}

// Closed and consistently oriented: every directed edge occurs once and its reverse once, so every
// edge lies in exactly two triangles that run along it in opposite directions.
bool ClosedAndOriented(const std::vector<Tri>& triangles, std::string* why) {
  const auto edges = DirectedEdges(triangles);
  for (const auto& [edge, count] : edges) {
    if (count != 1) {
      *why = "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " run " +
             std::to_string(count) + " times in one direction";
      return false;
    }
    if (edges.count({edge.second, edge.first}) == 0) {
      *why = "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " in one triangle";
      return false;
    }
  }
  return true;
}

// Each vertex's triangles form one disc: their edges opposite it chain into a single cycle.
bool VerticesAreManifold(const ObjFile& obj, std::string* why) {
  std::vector<std::map<int, int>> link(obj.vertices.size());  // v -> (b -> c) for triangles v b c
  for (const Tri& t : obj.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (!link[t[k]].emplace(t[(k + 1) % 3], t[(k + 2) % 3]).second) {
        *why = "vertex " + std::to_string(t[k]) + " is not a manifold vertex";
        return false;
      }
    }
  }
  for (size_t v = 0; v < link.size(); ++v) {
    if (link[v].empty()) {
      *why = "vertex " + std::to_string(v) + " is in no triangle";
      return false;
    }
    const int start = link[v].begin()->first;
    size_t steps = 0;
    int b = start;
    do {
      const auto next = link[v].find(b);
      if (next == link[v].end()) {
        *why = "vertex " + std::to_string(v) + ": its triangles do not close around it";
        return false;
      }
      b = next->second;
      ++steps;
    } while (b != start && steps <= link[v].size());
    if (steps != link[v].size()) {
      *why = "vertex " + std::to_string(v) + ": its triangles form more than one fan";
      return false;
    }
  }
  return true;
}

// Number of connected pieces (triangles joined through shared vertices).
int Components(const ObjFile& obj) {
  std::vector<int> parent(obj.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const Tri& t : obj.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::set<int> roots;
  for (const Tri& t : obj.triangles) roots.insert(find(t[0]));
  return static_cast<int>(roots.size());
}

int EulerCharacteristic(const ObjFile& obj) {
  std::set<std::pair<int, int>> edges;
  for (const Tri& t : obj.triangles) {
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  }
  return static_cast<int>(obj.vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(obj.triangles.size());
}

// Six times the signed volume of the tetrahedron a b c d.
double Orient(const V3& a, const V3& b, const V3& c, const V3& d) { return (b - a).cross(c - a).dot(d - a); }

// The segment p q crosses the triangle a b c at a point inside both (touching and coplanar cases
// excepted; `eps` in m^3 separates a sign from rounding).
bool SegmentCrossesTriangle(const V3& p, const V3& q, const V3& a, const V3& b, const V3& c, double eps) {
  const double dp = Orient(a, b, c, p), dq = Orient(a, b, c, q);
  if (!((dp > eps && dq < -eps) || (dp < -eps && dq > eps))) return false;
  const double s1 = Orient(p, q, a, b), s2 = Orient(p, q, b, c), s3 = Orient(p, q, c, a);
  return (s1 > eps && s2 > eps && s3 > eps) || (s1 < -eps && s2 < -eps && s3 < -eps);
}

// Two triangles meet other than along what they share. Triangles sharing an edge are not tested;
// sharing one vertex, only the edges opposite it can cross the other triangle (an edge from the
// shared vertex meets the other's plane there only).
bool TrianglesIntersect(const ObjFile& obj, const Tri& s, const Tri& t, double eps) {
  int shared = 0, shared_s = -1, shared_t = -1;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (s[i] == t[j]) {
        ++shared;
        shared_s = i;
        shared_t = j;
      }
    }
  }
  if (shared >= 2) return false;
  const auto& v = obj.vertices;
  auto edges_cross = [&](const Tri& e, int skip, const Tri& f) {
    for (int k = 0; k < 3; ++k) {
      if (shared == 1 && k != (skip + 1) % 3) continue;  // edge k runs e[k] -> e[k + 1]
      if (SegmentCrossesTriangle(v[e[k]], v[e[(k + 1) % 3]], v[f[0]], v[f[1]], v[f[2]], eps)) return true;
    }
    return false;
  };
  return edges_cross(s, shared_s, t) || edges_cross(t, shared_t, s);
}

// Pairs of triangles that intersect, by a sweep over x of their bounding boxes.
int SelfIntersections(const ObjFile& obj, double eps) {
  const size_t n = obj.triangles.size();
  std::vector<V3> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    const Tri& t = obj.triangles[i];
    lo[i] = obj.vertices[t[0]].cwiseMin(obj.vertices[t[1]]).cwiseMin(obj.vertices[t[2]]);
    hi[i] = obj.vertices[t[0]].cwiseMax(obj.vertices[t[1]]).cwiseMax(obj.vertices[t[2]]);
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return lo[a].x() < lo[b].x(); });
  int count = 0;
  for (size_t i = 0; i < n; ++i) {
    const size_t a = order[i];
    for (size_t j = i + 1; j < n && lo[order[j]].x() <= hi[a].x(); ++j) {
      const size_t b = order[j];
      if ((lo[a].array() > hi[b].array()).any() || (lo[b].array() > hi[a].array()).any()) continue;
      if (TrianglesIntersect(obj, obj.triangles[a], obj.triangles[b], eps)) ++count;
    }
  }
  return count;
}

// ---- the checks themselves, on shapes worked out by hand ----

ObjFile Tetrahedron() {  // the unit corner tetrahedron, outward: volume 1/6, V - E + F = 4 - 6 + 4
  ObjFile obj;
  obj.vertices = {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1)};
  obj.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return obj;
}

TEST(SurfaceChecksTest, TetrahedronIsClosedOrientedGenusZero) {
  ObjFile obj = Tetrahedron();
  std::string why;
  EXPECT_TRUE(ClosedAndOriented(obj.triangles, &why)) << why;
  EXPECT_TRUE(VerticesAreManifold(obj, &why)) << why;
  EXPECT_EQ(EulerCharacteristic(obj), 2);
  EXPECT_EQ(Components(obj), 1);
  double volume;
  V3 first;
  Moments(obj, &volume, &first);
  EXPECT_NEAR(volume, 1.0 / 6.0, 1e-15);
  EXPECT_TRUE((first / volume).isApprox(V3(0.25, 0.25, 0.25), 1e-12));
  EXPECT_EQ(SelfIntersections(obj, 1e-12), 0);
  // One face turned over: its three edges now run the same way as their neighbours'.
  std::swap(obj.triangles[3][1], obj.triangles[3][2]);
  EXPECT_FALSE(ClosedAndOriented(obj.triangles, &why));
  // One face missing: three edges in one triangle only.
  obj = Tetrahedron();
  obj.triangles.pop_back();
  EXPECT_FALSE(ClosedAndOriented(obj.triangles, &why));
}

TEST(SurfaceChecksTest, TwoTetrahedraSharingAVertexAreNotManifold) {
  ObjFile obj = Tetrahedron();
  obj.vertices.insert(obj.vertices.end(), {V3(-1, 0, 0), V3(0, -1, 0), V3(0, 0, -1)});
  // The corner tetrahedron mirrored through the origin, sharing vertex 0: closed, oriented, but
  // vertex 0 carries two fans (V - E + F = 7 - 12 + 8 = 3).
  const std::vector<Tri> mirrored = {{0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}};
  obj.triangles.insert(obj.triangles.end(), mirrored.begin(), mirrored.end());
  std::string why;
  EXPECT_TRUE(ClosedAndOriented(obj.triangles, &why)) << why;
  EXPECT_FALSE(VerticesAreManifold(obj, &why));
  EXPECT_EQ(EulerCharacteristic(obj), 3);
  double volume;
  V3 first;
  Moments(obj, &volume, &first);
  EXPECT_NEAR(volume, 2.0 / 6.0, 1e-15);
}

TEST(SurfaceChecksTest, CrossingTrianglesAreFound) {
  ObjFile obj;
  // A triangle in z = 0 and one standing through it at x = 0.25 (z from -1 to 1): they cross;
  // moved to x = 2, clear of it; moved so that they share a vertex, the standing one leaning
  // away (no crossing) and then through the other's interior (crossing by its opposite edge).
  obj.vertices = {V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.25, 0.2, -1), V3(0.25, 0.2, 1),
                  V3(0.25, -1, 0.5), V3(2, 0.2, -1), V3(2, 0.2, 1), V3(2, -1, 0.5),
                  V3(0, 0, 1), V3(-1, 0, 1), V3(0.3, 0.3, -1), V3(0.3, 0.3, 1)};
  const Tri flat = {0, 1, 2};
  EXPECT_TRUE(TrianglesIntersect(obj, flat, {3, 4, 5}, 1e-12));
  EXPECT_FALSE(TrianglesIntersect(obj, flat, {6, 7, 8}, 1e-12));
  EXPECT_FALSE(TrianglesIntersect(obj, flat, {0, 9, 10}, 1e-12));
  EXPECT_TRUE(TrianglesIntersect(obj, flat, {0, 11, 12}, 1e-12));
  EXPECT_FALSE(TrianglesIntersect(obj, flat, {0, 1, 9}, 1e-12));  // sharing an edge
}

// ---- the committed objects ----

class SurfaceObjectsTest : public ::testing::TestWithParam<SurfaceSpec> {
 protected:
  void SetUp() override {
    obj_ = ReadObj(ObjectPath(GetParam().name));
    ASSERT_FALSE(obj_.triangles.empty()) << ObjectPath(GetParam().name);
  }
  ObjFile obj_;
};

TEST_P(SurfaceObjectsTest, IsOneGroupOfTriangles) {
  EXPECT_TRUE(obj_.bad_lines.empty()) << obj_.bad_lines.front();
  ASSERT_EQ(obj_.groups.size(), 1u);
  EXPECT_EQ(obj_.groups[0], GetParam().name);
  EXPECT_EQ(obj_.objects, 0);
  EXPECT_EQ(obj_.faces_before_group, 0);
  for (const Tri& t : obj_.triangles) {
    for (int v : t) ASSERT_TRUE(v >= 0 && v < static_cast<int>(obj_.vertices.size()));
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[2] != t[0]);
  }
}

TEST_P(SurfaceObjectsTest, HasTheCountsOfItsProfile) {
  EXPECT_EQ(static_cast<int>(obj_.vertices.size()), GetParam().vertices);
  EXPECT_EQ(static_cast<int>(obj_.triangles.size()), GetParam().triangles);
}

TEST_P(SurfaceObjectsTest, IsClosedConsistentlyOrientedAndManifold) {
  std::string why;
  EXPECT_TRUE(ClosedAndOriented(obj_.triangles, &why)) << why;
  EXPECT_TRUE(VerticesAreManifold(obj_, &why)) << why;
  EXPECT_EQ(Components(obj_), 1);
}

TEST_P(SurfaceObjectsTest, EulerCharacteristicGivesItsGenus) {
  EXPECT_EQ(EulerCharacteristic(obj_), GetParam().euler);
}

// Outward normals give a positive volume; the volume matches the design's solid within 1% and the
// solid as built (48-gon sections, chords on the arcs) to rounding.
TEST_P(SurfaceObjectsTest, VolumeIsThatOfTheProfile) {
  double volume;
  V3 first;
  Moments(obj_, &volume, &first);
  EXPECT_GT(volume, 0.0);
  EXPECT_NEAR(volume, GetParam().volume_mm3 * kMm3, 0.01 * GetParam().volume_mm3 * kMm3);
  EXPECT_NEAR(volume, GetParam().faceted_volume_mm3 * kMm3, 1e-6 * GetParam().faceted_volume_mm3 * kMm3);
  // Symmetric about the xz plane (the mug's handle lies in it); the cup and bottle about z.
  const V3 com = first / volume;
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  if (GetParam().euler == 2) {
    EXPECT_NEAR(com.x(), 0.0, 1e-9);
  }
}

TEST_P(SurfaceObjectsTest, BoundingBoxAsDesigned) {
  V3 lo = obj_.vertices[0], hi = obj_.vertices[0];
  for (const V3& v : obj_.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lo[k], GetParam().box_min_mm[k] * 1e-3, 1e-4) << "axis " << k;
    EXPECT_NEAR(hi[k], GetParam().box_max_mm[k] * 1e-3, 1e-4) << "axis " << k;
  }
}

TEST_P(SurfaceObjectsTest, VerticesAreWelded) {
  double closest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < obj_.vertices.size(); ++i) {
    for (size_t j = i + 1; j < obj_.vertices.size(); ++j) {
      closest = std::min(closest, (obj_.vertices[i] - obj_.vertices[j]).norm());
    }
  }
  EXPECT_GT(closest, 1e-9);
}

TEST_P(SurfaceObjectsTest, DoesNotIntersectItself) {
  // Coordinates are about 0.1 m and exact to 1 nm: 1e-18 m^3 is far above rounding and far below
  // the smallest real crossing (1 mm triangles, 1 um deep).
  EXPECT_EQ(SelfIntersections(obj_, 1e-18), 0);
}

// The cup's centre of mass by hand: first moments about z = 0 of the outer cylinder, less the
// cavity, plus the rim half disc (its centroid 4a / (3 pi) above z = 97.5), over the volume.
TEST(CupSurfaceTest, CentreOfMassHeight) {
  const ObjFile obj = ReadObj(ObjectPath("cup_surface"));
  double volume;
  V3 first;
  Moments(obj, &volume, &first);
  const double rim = 2 * kPi * 37.5 * (0.5 * kPi * 2.5 * 2.5);
  const double moment = kPi * 40.0 * 40.0 * 97.5 * 97.5 / 2 -
                        kPi * 35.0 * 35.0 * (97.5 * 97.5 - 8.0 * 8.0) / 2 +
                        rim * (97.5 + 4 * 2.5 / (3 * kPi));
  const double z = moment / Cup().volume_mm3 * 1e-3;  // about 40.2 mm
  EXPECT_NEAR(first.z() / volume, z, 0.01 * z);
}

INSTANTIATE_TEST_SUITE_P(SurfaceObjects, SurfaceObjectsTest, ::testing::Values(Cup(), Mug(), Bottle()),
                         [](const ::testing::TestParamInfo<SurfaceSpec>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
