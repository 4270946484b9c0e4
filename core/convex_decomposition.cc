// The HACD adapter (Debian libbullet-extras-dev, libHACD-float64: HACD's Real is double) and the
// decomposition cache. HACD types appear in this file only.
#include "core/convex_decomposition.h"

#include <HACD/hacdHACD.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/fnv1a.h"

namespace graspsim {
namespace {

static_assert(std::is_same<HACD::Real, double>::value, "HACD must be built with double coordinates");

std::uint64_t KeyHash(const MeshPart& surface, const DecompositionOptions& options) {
  Fnv1a h;
  h.Value(static_cast<std::uint64_t>(surface.vertices.size()));
  h.Value(static_cast<std::uint64_t>(surface.triangles.size()));
  for (const Vec3& v : surface.vertices) {
    const double xyz[3] = {v.x(), v.y(), v.z()};
    h.Bytes(xyz, sizeof(xyz));
  }
  for (const Eigen::Vector3i& t : surface.triangles) {
    const std::int32_t abc[3] = {t[0], t[1], t[2]};
    h.Bytes(abc, sizeof(abc));
  }
  h.Value(options.concavity);
  h.Value(static_cast<std::int32_t>(options.min_clusters));
  h.Value(static_cast<std::int32_t>(options.max_vertices_per_hull));
  h.Value(static_cast<std::uint8_t>(options.extra_distance_points));
  h.Value(static_cast<std::uint8_t>(options.face_points));
  return h.hash();
}

std::string Hex16(std::uint64_t v) {
  static const char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[i] = kDigits[v & 0xf];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Cache file, version 1 (native byte order, little-endian on every supported machine):
//   "GSDECOMP" (8 bytes) | u32 version | u64 key | f64 deviation (m) | u32 flat_thickened |
//   u32 flat_dropped | u32 hull count | per hull: u32 vertex count, u32 triangle count,
//   3 f64 per vertex (m), 3 i32 per triangle | u64 FNV-1a of every byte before it.

constexpr char kMagic[8] = {'G', 'S', 'D', 'E', 'C', 'O', 'M', 'P'};
// Raised whenever the layout or what DecomposeConvex computes changes: older files are then
// recomputed and rewritten.
constexpr std::uint32_t kFormatVersion = 1;

template <typename T>
void Put(std::string* out, const T& v) {
  static_assert(std::is_trivially_copyable<T>::value, "plain values only");
  out->append(reinterpret_cast<const char*>(&v), sizeof(T));
}

std::string Serialize(std::uint64_t key, const Decomposition& d) {
  std::string out(kMagic, sizeof(kMagic));
  Put(&out, kFormatVersion);
  Put(&out, key);
  Put(&out, d.deviation);
  Put(&out, static_cast<std::uint32_t>(d.flat_thickened));
  Put(&out, static_cast<std::uint32_t>(d.flat_dropped));
  Put(&out, static_cast<std::uint32_t>(d.hulls.size()));
  for (const MeshPart& hull : d.hulls) {
    Put(&out, static_cast<std::uint32_t>(hull.vertices.size()));
    Put(&out, static_cast<std::uint32_t>(hull.triangles.size()));
    for (const Vec3& v : hull.vertices) {
      Put(&out, v.x());
      Put(&out, v.y());
      Put(&out, v.z());
    }
    for (const Eigen::Vector3i& t : hull.triangles) {
      for (int k = 0; k < 3; ++k) Put(&out, static_cast<std::int32_t>(t[k]));
    }
  }
  Fnv1a h;
  h.Bytes(out.data(), out.size());
  Put(&out, h.hash());
  return out;
}

class Reader {
 public:
  Reader(const std::string& data, size_t end) : data_(data), end_(end) {}
  template <typename T>
  bool Get(T* v) {
    if (end_ - pos_ < sizeof(T)) return false;
    std::memcpy(v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }
  size_t remaining() const { return end_ - pos_; }

 private:
  const std::string& data_;
  size_t end_;
  size_t pos_{0};
};

// True when `data` is a whole, undamaged version-1 file for `key`; fills `d`.
bool Deserialize(const std::string& data, std::uint64_t key, Decomposition* d) {
  constexpr size_t kHeader = sizeof(kMagic) + 4 + 8 + 8 + 4 + 4 + 4;
  if (data.size() < kHeader + 8) return false;
  const size_t body = data.size() - 8;
  std::uint64_t stored_sum;
  std::memcpy(&stored_sum, data.data() + body, 8);
  Fnv1a h;
  h.Bytes(data.data(), body);
  if (h.hash() != stored_sum) return false;
  if (std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) return false;
  Reader r(data, body);
  char magic[sizeof(kMagic)];
  std::uint32_t version = 0, thickened = 0, flat = 0, count = 0;
  std::uint64_t stored_key = 0;
  double deviation = 0.0;
  if (!r.Get(&magic) || !r.Get(&version) || version != kFormatVersion) return false;
  if (!r.Get(&stored_key) || stored_key != key) return false;
  if (!r.Get(&deviation) || !std::isfinite(deviation) || deviation < 0.0) return false;
  if (!r.Get(&thickened) || !r.Get(&flat) || !r.Get(&count) || count == 0) return false;
  std::vector<MeshPart> hulls(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    std::uint32_t nv = 0, nt = 0;
    if (!r.Get(&nv) || !r.Get(&nt) || nv < 4 || nt < 4) return false;
    const std::uint64_t need = 24ull * nv + 12ull * nt;
    if (need > r.remaining()) return false;
    MeshPart& hull = hulls[i];
    hull.vertices.resize(nv);
    for (Vec3& v : hull.vertices) {
      double xyz[3] = {0.0, 0.0, 0.0};
      r.Get(&xyz);
      if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2])) return false;
      v = Vec3(xyz[0], xyz[1], xyz[2]);
    }
    hull.triangles.resize(nt);
    for (Eigen::Vector3i& t : hull.triangles) {
      std::int32_t abc[3] = {0, 0, 0};
      r.Get(&abc);
      for (int k = 0; k < 3; ++k) {
        if (abc[k] < 0 || static_cast<std::uint32_t>(abc[k]) >= nv) return false;
        t[k] = abc[k];
      }
    }
  }
  if (r.remaining() != 0) return false;
  d->hulls = std::move(hulls);
  d->deviation = deviation;
  d->flat_thickened = static_cast<int>(thickened);
  d->flat_dropped = static_cast<int>(flat);
  return true;
}

bool ReadWholeFile(const std::string& path, std::string* data) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return false;
  in.seekg(0, std::ios::beg);
  data->resize(static_cast<size_t>(size));
  in.read(data->data(), size);
  return static_cast<bool>(in);
}

// ---------------------------------------------------------------------------------------------
// HACD.

// HACD keeps process-wide state (its cancel flag, among others): one call at a time.
std::mutex& HacdMutex() {
  static std::mutex mutex;
  return mutex;
}

// One of HACD's parts: the vertices of its hull (object frame, m) and the surface triangles it
// was made from.
struct HacdPart {
  std::vector<Vec3> points;
  std::vector<int> triangles;
};

std::vector<HacdPart> RunHacd(const MeshPart& surface, const DecompositionOptions& options,
                              const std::string& source) {
  // Copies: Compute() normalises its input in place.
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(surface.vertices.size());
  for (const Vec3& v : surface.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(surface.triangles.size());
  for (const Eigen::Vector3i& t : surface.triangles) triangles.emplace_back(t[0], t[1], t[2]);

  std::lock_guard<std::mutex> lock(HacdMutex());
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(0.1);  // HACD's default alpha
  hacd.SetVolumeWeight(0.0);     // beta: HACD's cost never uses it; 0 skips a volume per merge
  hacd.SetNClusters(static_cast<size_t>(options.min_clusters));
  hacd.SetNVerticesPerCH(static_cast<size_t>(options.max_vertices_per_hull));
  hacd.SetConcavity(options.concavity);
  hacd.SetAddExtraDistPoints(options.extra_distance_points);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(options.face_points);
  if (!hacd.Compute()) throw InputError(source, "convex decomposition (HACD) failed");
  const size_t n = hacd.GetNClusters();
  std::vector<HacdPart> parts(n);
  for (size_t p = 0; p < n; ++p) {
    const size_t nv = hacd.GetNPointsCH(p);
    const size_t nt = hacd.GetNTrianglesCH(p);
    std::vector<HACD::Vec3<HACD::Real>> hull_points(nv);
    std::vector<HACD::Vec3<long>> hull_triangles(nt);
    if (nv == 0 || !hacd.GetCH(p, hull_points.data(), hull_triangles.data())) continue;
    parts[p].points.reserve(nv);
    for (const auto& q : hull_points) parts[p].points.emplace_back(q.X(), q.Y(), q.Z());
  }
  const long* partition = hacd.GetPartition();
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    if (partition[t] >= 0 && static_cast<size_t>(partition[t]) < n) {
      parts[partition[t]].triangles.push_back(static_cast<int>(t));
    }
  }
  return parts;
}

// Distance s > `min_distance` along the ray p + s d to triangle abc (Moller-Trumbore), or infinity.
double RayTriangle(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c, double min_distance) {
  const double kNone = std::numeric_limits<double>::infinity();
  const Vec3 e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) <= 1e-12 * e1.norm() * e2.norm()) return kNone;  // parallel
  const Vec3 q = p - a;
  const double u = q.dot(h) / det;
  if (u < 0.0 || u > 1.0) return kNone;
  const Vec3 r = q.cross(e1);
  const double v = d.dot(r) / det;
  if (v < 0.0 || u + v > 1.0) return kNone;
  const double s = e2.dot(r) / det;
  return s > min_distance ? s : kNone;
}

// A flat HACD part (a planar patch of the surface) made solid: its points and their copies moved
// inward (against the patch's outward normal) by `length` or half the distance to the surface
// behind the patch, whichever is smaller. Null when the patch has no side (its triangles' normals
// cancel) or its points are collinear.
std::optional<MeshPart> ThickenFlatPart(const MeshPart& surface, const HacdPart& part, double length,
                                        double min_distance, const std::string& name) {
  Vec3 normal = Vec3::Zero();
  double area = 0.0;
  std::vector<char> in_part(surface.triangles.size(), 0);
  std::vector<int> vertex_ids;
  for (int t : part.triangles) {
    const Eigen::Vector3i& tri = surface.triangles[t];
    const Vec3& a = surface.vertices[tri[0]];
    const Vec3 n = (surface.vertices[tri[1]] - a).cross(surface.vertices[tri[2]] - a);
    normal += n;
    area += n.norm();
    in_part[t] = 1;
    vertex_ids.insert(vertex_ids.end(), tri.data(), tri.data() + 3);
  }
  if (!(normal.norm() > 1e-6 * area)) return std::nullopt;
  normal.normalize();
  std::sort(vertex_ids.begin(), vertex_ids.end());
  vertex_ids.erase(std::unique(vertex_ids.begin(), vertex_ids.end()), vertex_ids.end());
  double thickness = length;
  for (int id : vertex_ids) {
    const Vec3& p = surface.vertices[id];
    for (size_t t = 0; t < surface.triangles.size(); ++t) {
      if (in_part[t]) continue;
      const Eigen::Vector3i& tri = surface.triangles[t];
      const double s = RayTriangle(p, -normal, surface.vertices[tri[0]], surface.vertices[tri[1]],
                                   surface.vertices[tri[2]], min_distance);
      thickness = std::min(thickness, 0.5 * s);
    }
  }
  std::vector<Vec3> points;
  points.reserve(2 * vertex_ids.size());
  for (int id : vertex_ids) {
    points.push_back(surface.vertices[id]);
    points.push_back(surface.vertices[id] - thickness * normal);
  }
  try {
    return ConvexHullPart(points, name);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

void CheckSurface(const MeshPart& surface, const std::string& source) {
  const auto fail = [&](const std::string& what) {
    throw InputError(source, "convex decomposition: " + what);
  };
  if (surface.vertices.size() < 4 || surface.triangles.size() < 4) {
    fail("the surface needs at least 4 vertices and 4 triangles (it has " +
         std::to_string(surface.vertices.size()) + " and " + std::to_string(surface.triangles.size()) + ")");
  }
  for (size_t i = 0; i < surface.vertices.size(); ++i) {
    if (!surface.vertices[i].allFinite()) fail("vertex " + std::to_string(i) + " is not finite");
  }
  const int n = static_cast<int>(surface.vertices.size());
  for (size_t i = 0; i < surface.triangles.size(); ++i) {
    const Eigen::Vector3i& t = surface.triangles[i];
    if ((t.array() < 0).any() || (t.array() >= n).any()) {
      fail("triangle " + std::to_string(i) + " has a vertex index outside 0.." + std::to_string(n - 1));
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      fail("triangle " + std::to_string(i) + " repeats a vertex");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Deviation.

// Closest point to p on triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct HullPlanes {
  const MeshPart* hull;
  std::vector<Vec3> normals;    // unit, outward
  std::vector<double> offsets;  // m: n . x = offset on the face
};

HullPlanes MakePlanes(const MeshPart& hull) {
  HullPlanes h{&hull, {}, {}};
  for (const Eigen::Vector3i& t : hull.triangles) {
    const Vec3& a = hull.vertices[t[0]];
    const Vec3 n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    const double len = n.norm();
    if (!(len > 0.0)) continue;
    h.normals.push_back(n / len);
    h.offsets.push_back(h.normals.back().dot(a));
  }
  return h;
}

// True when p is inside the hull or within `tolerance` (m) of it.
bool Inside(const HullPlanes& h, const Vec3& p, double tolerance) {
  for (size_t f = 0; f < h.normals.size(); ++f)
    if (h.normals[f].dot(p) - h.offsets[f] > tolerance) return false;
  return true;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool DecompositionOptions::IsValid(std::string* error) const {
  std::string message;
  if (!std::isfinite(concavity) || !(concavity > 0.0)) {
    message = "concavity must be a finite number > 0 (HACD units: the bounding-box diagonal is 2000)";
  } else if (min_clusters < 1) {
    message = "min_clusters must be >= 1";
  } else if (max_vertices_per_hull < 4) {
    message = "max_vertices_per_hull must be >= 4";
  }
  if (error) *error = message;
  return message.empty();
}

std::string DecompositionCacheKey(const MeshPart& surface, const DecompositionOptions& options) {
  return Hex16(KeyHash(surface, options));
}

std::string DecompositionCachePath(const MeshPart& surface, const DecompositionOptions& options) {
  return options.cache_dir + "/" + DecompositionCacheKey(surface, options) + ".decomp";
}

double UnionSurfaceDeviation(const MeshPart& surface, const std::vector<MeshPart>& hulls) {
  std::vector<HullPlanes> planes;
  planes.reserve(hulls.size());
  for (const MeshPart& hull : hulls) planes.push_back(MakePlanes(hull));
  double deviation = 0.0;
  std::vector<std::pair<double, size_t>> outside;  // (lower bound on the distance, hull)
  for (const Vec3& p : surface.vertices) {
    double depth = -1.0;  // the largest depth inside a containing hull; < 0: inside none
    outside.clear();
    for (size_t h = 0; h < planes.size(); ++h) {
      const HullPlanes& hp = planes[h];
      double above = -std::numeric_limits<double>::infinity();  // largest signed plane distance
      for (size_t f = 0; f < hp.normals.size(); ++f) above = std::max(above, hp.normals[f].dot(p) - hp.offsets[f]);
      if (above <= 0.0) {
        depth = std::max(depth, -above);
      } else {
        outside.emplace_back(above, h);
      }
    }
    if (depth >= 0.0) {
      deviation = std::max(deviation, depth);
      continue;
    }
    // Outside every hull: the distance to the nearest one, its faces tried in order of the plane
    // bound (a convex set is at least as far as any of its face planes).
    std::sort(outside.begin(), outside.end());
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& [bound, h] : outside) {
      if (bound >= nearest) break;
      const MeshPart& hull = *planes[h].hull;
      for (const Eigen::Vector3i& t : hull.triangles) {
        const Vec3 q = ClosestOnTriangle(p, hull.vertices[t[0]], hull.vertices[t[1]], hull.vertices[t[2]]);
        nearest = std::min(nearest, (q - p).norm());
      }
    }
    if (std::isfinite(nearest)) deviation = std::max(deviation, nearest);
  }
  return deviation;
}

Decomposition DecomposeConvex(const MeshPart& surface, const DecompositionOptions& options,
                              const std::string& source) {
  const auto start = std::chrono::steady_clock::now();
  std::string error;
  if (!options.IsValid(&error)) throw InputError(source, "convex decomposition: " + error);
  CheckSurface(surface, source);
  const std::string base = surface.name.empty() ? std::string("hull_") : surface.name + "_hull_";

  const std::uint64_t key = KeyHash(surface, options);
  std::string cache_path;
  if (!options.cache_dir.empty()) {
    cache_path = options.cache_dir + "/" + Hex16(key) + ".decomp";
    std::string data;
    Decomposition cached;
    if (ReadWholeFile(cache_path, &data) && Deserialize(data, key, &cached)) {
      for (size_t i = 0; i < cached.hulls.size(); ++i) cached.hulls[i].name = base + std::to_string(i);
      cached.from_cache = true;
      cached.seconds = SecondsSince(start);
      return cached;
    }
  }

  // A flat part is thickened inward by at most HACD's concavity tolerance, in metres.
  const double diagonal = ComputeBoundingBox(surface).Size().norm();
  const double tolerance = options.concavity / 2000.0 * diagonal;
  Decomposition result;
  std::vector<MeshPart> slabs;
  for (const HacdPart& part : RunHacd(surface, options, source)) {
    try {
      result.hulls.push_back(ConvexHullPart(part.points, base));
      continue;
    } catch (const std::invalid_argument&) {  // flat (or fewer than 4 points): no volume
    }
    if (std::optional<MeshPart> slab = ThickenFlatPart(surface, part, tolerance, 1e-9 * diagonal, base)) {
      slabs.push_back(std::move(*slab));
    } else {
      ++result.flat_dropped;
    }
  }
  // A slab inside one of the solid parts adds nothing.
  std::vector<HullPlanes> solids;
  for (const MeshPart& hull : result.hulls) solids.push_back(MakePlanes(hull));
  for (MeshPart& slab : slabs) {
    const bool covered = std::any_of(solids.begin(), solids.end(), [&](const HullPlanes& solid) {
      return std::all_of(slab.vertices.begin(), slab.vertices.end(),
                         [&](const Vec3& v) { return Inside(solid, v, 1e-9 * diagonal); });
    });
    if (covered) {
      ++result.flat_dropped;
    } else {
      result.hulls.push_back(std::move(slab));
      ++result.flat_thickened;
    }
  }
  for (size_t i = 0; i < result.hulls.size(); ++i) result.hulls[i].name = base + std::to_string(i);
  if (result.hulls.empty()) {
    throw InputError(source, "convex decomposition: HACD gave no part with volume (" +
                                 std::to_string(result.flat_dropped) + " flat parts without a side)");
  }
  result.deviation = UnionSurfaceDeviation(surface, result.hulls);
  if (!cache_path.empty()) WriteFileAtomic(cache_path, Serialize(key, result));
  result.seconds = SecondsSince(start);
  return result;
}

double DeviationBound(const MeshPart& surface) {
  return kDeviationBoundShare * ComputeBoundingBox(surface).Size().norm();
}

std::string DeviationWarning(const Decomposition& decomposition, double bound, const std::string& source) {
  if (decomposition.deviation <= bound) return "";
  char buf[400];
  std::snprintf(buf, sizeof(buf),
                "the convex decomposition (%zu parts, %d flat parts thickened, %d dropped) deviates %.2f mm from the "
                "surface, beyond the bound %.2f mm (%.0f%% of the bounding-box diagonal): the dynamics body is not "
                "the object's shape; a lower object.decomposition.concavity or a mesh of convex parts may keep it",
                decomposition.hulls.size(), decomposition.flat_thickened, decomposition.flat_dropped,
                decomposition.deviation * 1e3, bound * 1e3, kDeviationBoundShare * 100);
  return source + ": " + buf;
}

}  // namespace graspsim
