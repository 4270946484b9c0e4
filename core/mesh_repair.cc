// Mesh import repairs (docs/design.md section 4, "Object meshes: convex parts or one surface").
#include "core/mesh_repair.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.h"

namespace graspsim {
namespace {

using Triangle = Eigen::Vector3i;

// Twice the area of a triangle at most this fraction of D^2 (D the bounding-box diagonal) counts
// as zero area: the sliver threshold of IsConvex.
constexpr double kDegenerateDoubleArea = 1e-12;
// A patch whose signed volume (filled) is within this fraction of the sum of its tetrahedra's
// magnitudes is flat: it has no inside, and its winding is left as the walk made it.
constexpr double kFlatPatchVolume = 1e-9;

std::string Count(int n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

class DisjointSets {
 public:
  explicit DisjointSets(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int Find(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

bool LexLess(const Vec3& a, const Vec3& b) {
  if (a.x() != b.x()) return a.x() < b.x();
  if (a.y() != b.y()) return a.y() < b.y();
  return a.z() < b.z();
}

using Cell = std::array<std::int64_t, 3>;

struct CellHash {
  size_t operator()(const Cell& c) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};

// Joins in `sets` the vertices `ids` of `points` linked by distances <= tol (m), transitively: the
// clusters are the connected components of that "near" relation, whatever the order of the input.
// tol = 0 joins vertices at exactly one position.
void WeldClusters(const std::vector<Vec3>& points, const std::vector<int>& ids, const Vec3& origin,
                  double tol, DisjointSets* sets) {
  if (tol == 0.0) {
    std::vector<int> sorted = ids;
    std::sort(sorted.begin(), sorted.end(),
              [&](int a, int b) { return LexLess(points[a], points[b]) || (points[a] == points[b] && a < b); });
    for (size_t k = 1; k < sorted.size(); ++k)
      if (points[sorted[k]] == points[sorted[k - 1]]) sets->Join(sorted[k], sorted[k - 1]);
    return;
  }
  // Grid cells of side tol: two points within tol of each other lie in the same or adjacent cells.
  std::vector<std::pair<Cell, int>> cells;
  cells.reserve(ids.size());
  for (int i : ids) {
    const Vec3 q = (points[i] - origin) / tol;
    cells.push_back({Cell{static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
                          static_cast<std::int64_t>(std::floor(q.z()))},
                     i});
  }
  std::sort(cells.begin(), cells.end());
  std::unordered_map<Cell, std::pair<size_t, size_t>, CellHash> range;
  range.reserve(cells.size());
  for (size_t k = 0; k < cells.size();) {
    size_t end = k;
    while (end < cells.size() && cells[end].first == cells[k].first) ++end;
    range.emplace(cells[k].first, std::make_pair(k, end));
    k = end;
  }
  const double tol_sq = tol * tol;
  for (const auto& [cell, own] : range) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const Cell other{cell[0] + dx, cell[1] + dy, cell[2] + dz};
          if (other < cell) continue;  // each pair of cells once
          const auto it = range.find(other);
          if (it == range.end()) continue;
          for (size_t a = own.first; a < own.second; ++a) {
            for (size_t b = other == cell ? a + 1 : it->second.first; b < it->second.second; ++b) {
              const int i = cells[a].second;
              const int j = cells[b].second;
              if ((points[i] - points[j]).squaredNorm() <= tol_sq) sets->Join(i, j);
            }
          }
        }
      }
    }
  }
}

// A directed edge a -> b of boundary `group` (a patch, or 0 for the whole surface).
struct DirectedEdge {
  int group;
  int a;
  int b;
  bool operator<(const DirectedEdge& o) const {
    return std::tie(group, a, b) < std::tie(o.group, o.a, o.b);
  }
};

struct Loop {
  int group{0};
  std::vector<std::pair<int, int>> edges;  // a -> b, each edge's b the next one's a
};

// Follows the directed boundary edges into loops, in the order of the sorted edges: from an
// unused edge, always the first unused edge leaving the current vertex in the same group, until
// the start vertex is reached (or no edge leaves, which only a surface oriented inconsistently
// gives: the chain is returned as it is).
std::vector<Loop> TraceLoops(std::vector<DirectedEdge> edges) {
  std::sort(edges.begin(), edges.end());
  std::vector<char> used(edges.size(), 0);
  auto first_unused = [&](int group, int from) -> int {
    auto it = std::lower_bound(edges.begin(), edges.end(), DirectedEdge{group, from, -1});
    for (; it != edges.end() && it->group == group && it->a == from; ++it) {
      const int k = static_cast<int>(it - edges.begin());
      if (!used[k]) return k;
    }
    return -1;
  };
  std::vector<Loop> loops;
  for (size_t s = 0; s < edges.size(); ++s) {
    if (used[s]) continue;
    Loop loop;
    loop.group = edges[s].group;
    used[s] = 1;
    loop.edges.emplace_back(edges[s].a, edges[s].b);
    const int start = edges[s].a;
    int at = edges[s].b;
    while (at != start) {
      const int k = first_unused(loop.group, at);
      if (k < 0) break;
      used[k] = 1;
      loop.edges.emplace_back(edges[k].a, edges[k].b);
      at = edges[k].b;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

Vec3 LoopCentroid(const Loop& loop, const std::vector<Vec3>& vertices) {
  Vec3 sum = Vec3::Zero();
  for (const auto& [a, b] : loop.edges) sum += vertices[a];
  return sum / static_cast<double>(loop.edges.size());
}

double TetraVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& r) {
  return (a - r).dot((b - r).cross(c - r)) / 6.0;
}

// One entry per triangle side: the undirected edge, the triangle and the side k (t[k] -> t[k+1]).
struct Side {
  int lo;
  int hi;
  int triangle;
  int k;
  bool operator<(const Side& o) const { return std::tie(lo, hi, triangle, k) < std::tie(o.lo, o.hi, o.triangle, o.k); }
};

std::vector<Side> SortedSides(const std::vector<Triangle>& triangles) {
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for (int t = 0; t < static_cast<int>(triangles.size()); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[t][k];
      const int b = triangles[t][(k + 1) % 3];
      sides.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  }
  std::sort(sides.begin(), sides.end());
  return sides;
}

// Calls f(begin, end) for each run of sides sharing one undirected edge.
template <typename F>
void ForEachEdge(const std::vector<Side>& sides, F f) {
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    f(i, j);
    i = j;
  }
}

// The edges of exactly one triangle, directed as that triangle traverses them.
std::vector<DirectedEdge> BoundaryEdges(const std::vector<Triangle>& triangles, const std::vector<Side>& sides) {
  std::vector<DirectedEdge> out;
  ForEachEdge(sides, [&](size_t i, size_t j) {
    if (j - i != 1) return;
    const Triangle& t = triangles[sides[i].triangle];
    out.push_back({0, t[sides[i].k], t[(sides[i].k + 1) % 3]});
  });
  return out;
}

// Throws InputError when every vertex is within `tol` (m) of the plane through the centroid
// normal to the direction of least spread.
void RejectFlat(const std::vector<Vec3>& vertices, double tol, const std::string& source) {
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : vertices) centroid += v;
  centroid /= static_cast<double>(vertices.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& v : vertices) cov += (v - centroid) * (v - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  const Vec3 normal = eig.eigenvectors().col(0);
  double deviation = 0.0;
  for (const Vec3& v : vertices) deviation = std::max(deviation, std::abs(normal.dot(v - centroid)));
  if (deviation <= tol) {
    throw InputError(source, "a single flat sheet has no volume (every vertex lies within " +
                                 std::to_string(tol) + " m of one plane)");
  }
}

}  // namespace

std::string MeshRepairReport::Summary() const {
  return "welded " + Count(welded_vertices, "vertex", "vertices") + ", " + std::to_string(degenerate_triangles) +
         " degenerate, " + std::to_string(duplicate_triangles) + " duplicate, " + std::to_string(flipped_faces) +
         " flipped, " + Count(holes, "hole", "holes") + ", " +
         Count(non_manifold_edges, "non-manifold edge", "non-manifold edges") + ", " +
         Count(components, "component", "components");
}

bool MeshRepairReport::Repaired() const {
  return welded_vertices > 0 || degenerate_triangles > 0 || duplicate_triangles > 0 || flipped_faces > 0;
}

MeshPart RepairSurface(const Mesh& mesh, const MeshRepairOptions& options, const std::string& source,
                       MeshRepairReport* report_out) {
  const double wt = options.weld_tolerance;
  if (!(wt == 0.0 || (wt >= 1e-15 && wt <= 0.1))) {
    throw std::invalid_argument("RepairSurface: weld_tolerance must be 0 or within [1e-15, 0.1], got " +
                                std::to_string(wt));
  }
  MeshRepairReport report;

  // All parts as one list of points and triangles.
  std::vector<Vec3> points;
  std::vector<Triangle> input;
  for (const MeshPart& part : mesh.parts) {
    const int offset = static_cast<int>(points.size());
    const int n = static_cast<int>(part.vertices.size());
    for (const Vec3& v : part.vertices) {
      if (!v.allFinite()) throw InputError(source, "mesh part '" + part.name + "' has a non-finite vertex");
      points.push_back(v);
    }
    for (const Triangle& t : part.triangles) {
      if ((t.array() < 0).any() || (t.array() >= n).any())
        throw InputError(source, "mesh part '" + part.name + "' has a triangle index out of range");
      input.push_back(t + Triangle::Constant(offset));
    }
  }
  report.input_vertices = static_cast<int>(points.size());
  report.input_triangles = static_cast<int>(input.size());
  if (input.empty()) throw InputError(source, "mesh has no triangles");

  // The vertices the triangles use, and their bounding box.
  std::vector<char> in_use(points.size(), 0);
  for (const Triangle& t : input)
    for (int k = 0; k < 3; ++k) in_use[t[k]] = 1;
  std::vector<int> ids;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (!in_use[i]) continue;
    ids.push_back(i);
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  const double diagonal = (hi - lo).norm();
  const double tol = wt * diagonal;

  // Weld: each cluster becomes its lexicographically smallest member; the welded vertices are
  // numbered in lexicographic order.
  DisjointSets sets(static_cast<int>(points.size()));
  WeldClusters(points, ids, lo, tol, &sets);
  std::vector<int> representative(points.size(), -1);
  for (int i : ids) {
    int& r = representative[sets.Find(i)];
    if (r < 0 || LexLess(points[i], points[r])) r = i;
  }
  std::vector<int> clusters;
  for (int i : ids)
    if (sets.Find(i) == i) clusters.push_back(representative[i]);
  std::sort(clusters.begin(), clusters.end(), [&](int a, int b) { return LexLess(points[a], points[b]); });
  report.welded_vertices = static_cast<int>(ids.size() - clusters.size());
  std::vector<int> welded_index(points.size(), -1);
  for (int k = 0; k < static_cast<int>(clusters.size()); ++k) welded_index[sets.Find(clusters[k])] = k;
  std::vector<Vec3> welded(clusters.size());
  for (size_t k = 0; k < clusters.size(); ++k) welded[k] = points[clusters[k]];

  // Drop degenerate triangles; start each kept one at its smallest index (winding kept).
  const double min_double_area = kDegenerateDoubleArea * diagonal * diagonal;
  std::vector<Triangle> kept;
  kept.reserve(input.size());
  for (const Triangle& t : input) {
    Triangle w(welded_index[sets.Find(t[0])], welded_index[sets.Find(t[1])], welded_index[sets.Find(t[2])]);
    const bool collapsed = w[0] == w[1] || w[1] == w[2] || w[2] == w[0];
    if (collapsed || (welded[w[1]] - welded[w[0]]).cross(welded[w[2]] - welded[w[0]]).norm() <= min_double_area) {
      ++report.degenerate_triangles;
      continue;
    }
    int first = 0;
    for (int k = 1; k < 3; ++k)
      if (w[k] < w[first]) first = k;
    kept.emplace_back(w[first], w[(first + 1) % 3], w[(first + 2) % 3]);
  }

  // Canonical order: by the sorted vertex triple, then the winding; duplicates are then adjacent.
  auto sorted_triple = [](const Triangle& t) {
    std::array<int, 3> s{t[0], t[1], t[2]};
    std::sort(s.begin(), s.end());
    return s;
  };
  std::sort(kept.begin(), kept.end(), [&](const Triangle& a, const Triangle& b) {
    const auto sa = sorted_triple(a), sb = sorted_triple(b);
    if (sa != sb) return sa < sb;
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  });
  std::vector<Triangle> triangles;
  triangles.reserve(kept.size());
  for (size_t k = 0; k < kept.size(); ++k) {
    if (k > 0 && sorted_triple(kept[k]) == sorted_triple(kept[k - 1])) {
      ++report.duplicate_triangles;
      continue;
    }
    triangles.push_back(kept[k]);
  }
  if (triangles.empty()) {
    throw InputError(source, "no triangle left after repair (all " + std::to_string(input.size()) +
                                 " triangles are degenerate or duplicates)");
  }

  // Remove vertices no kept triangle uses (the order stays lexicographic).
  std::vector<int> compact(welded.size(), -1);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) compact[t[k]] = 0;
  MeshPart surface;
  surface.name = "surface";
  for (size_t k = 0; k < welded.size(); ++k) {
    if (compact[k] < 0) continue;
    compact[k] = static_cast<int>(surface.vertices.size());
    surface.vertices.push_back(welded[k]);
  }
  for (Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) t[k] = compact[t[k]];
  RejectFlat(surface.vertices, std::max(tol, kDegenerateDoubleArea * diagonal), source);

  // Edges: boundary (one triangle), manifold (two), non-manifold (more); edge-connected components.
  const int nt = static_cast<int>(triangles.size());
  const std::vector<Side> sides = SortedSides(triangles);
  std::vector<std::array<int, 3>> neighbour(nt, {-1, -1, -1});  // across manifold side k
  DisjointSets connected(nt);
  ForEachEdge(sides, [&](size_t i, size_t j) {
    const size_t n = j - i;
    if (n == 1) ++report.boundary_edges;
    if (n > 2) ++report.non_manifold_edges;
    for (size_t k = i + 1; k < j; ++k) connected.Join(sides[i].triangle, sides[k].triangle);
    if (n == 2) {
      neighbour[sides[i].triangle][sides[i].k] = sides[i + 1].triangle;
      neighbour[sides[i + 1].triangle][sides[i + 1].k] = sides[i].triangle;
    }
  });
  for (int t = 0; t < nt; ++t)
    if (connected.Find(t) == t) ++report.components;

  // Consistent winding per patch (breadth-first over manifold edges, each patch's first triangle
  // in canonical order keeping its winding).
  auto forward = [&](int t, int k) {  // does triangle t, as currently wound, run its side k from lo to hi?
    return triangles[t][k] < triangles[t][(k + 1) % 3];
  };
  std::vector<char> flip(nt, 0);
  std::vector<int> patch(nt, -1);
  int num_patches = 0;
  std::vector<int> members;
  for (int seed = 0; seed < nt; ++seed) {
    if (patch[seed] >= 0) continue;
    const int p = num_patches++;
    members.assign(1, seed);
    patch[seed] = p;
    for (size_t q = 0; q < members.size(); ++q) {
      const int t = members[q];
      for (int k = 0; k < 3; ++k) {
        const int u = neighbour[t][k];
        if (u < 0 || patch[u] >= 0) continue;
        int ku = 0;  // the shared side of u (two kept triangles share at most one edge)
        while (ku < 2 && neighbour[u][ku] != t) ++ku;
        const bool t_forward = forward(t, k) != static_cast<bool>(flip[t]);
        flip[u] = forward(u, ku) == t_forward;  // u must run the shared edge the other way
        patch[u] = p;
        members.push_back(u);
      }
    }
  }
  // Outward: each patch's signed volume, its boundary (the sides without a neighbour) closed by
  // fans as FilledCopy closes them, must be positive.
  const Vec3 reference = 0.5 * (lo + hi);
  const std::vector<Vec3>& v = surface.vertices;
  std::vector<double> patch_volume(num_patches, 0.0);
  std::vector<double> patch_scale(num_patches, 0.0);  // sum of the terms' magnitudes
  std::vector<DirectedEdge> patch_boundary;
  for (int t = 0; t < nt; ++t) {
    const Triangle& tri = triangles[t];
    const double volume = TetraVolume(v[tri[0]], v[tri[1]], v[tri[2]], reference);
    patch_volume[patch[t]] += flip[t] ? -volume : volume;
    patch_scale[patch[t]] += std::abs(volume);
    for (int k = 0; k < 3; ++k) {
      if (neighbour[t][k] >= 0) continue;
      const int a = tri[k], b = tri[(k + 1) % 3];
      patch_boundary.push_back(flip[t] ? DirectedEdge{patch[t], b, a} : DirectedEdge{patch[t], a, b});
    }
  }
  for (const Loop& loop : TraceLoops(patch_boundary)) {
    const Vec3 c = LoopCentroid(loop, v);
    for (const auto& [a, b] : loop.edges) {
      const double volume = TetraVolume(v[b], v[a], c, reference);
      patch_volume[loop.group] += volume;
      patch_scale[loop.group] += std::abs(volume);
    }
  }
  for (int t = 0; t < nt; ++t) {
    // A flat patch (volume within round-off of zero) keeps the winding of its first triangle.
    const int p = patch[t];
    if (patch_volume[p] < -kFlatPatchVolume * patch_scale[p]) flip[t] = !flip[t];
    if (!flip[t]) continue;
    std::swap(triangles[t][1], triangles[t][2]);
    ++report.flipped_faces;
  }
  surface.triangles = std::move(triangles);

  // What is left: boundary loops, and whether the surface is closed.
  const std::vector<Side> final_sides = SortedSides(surface.triangles);
  report.holes = static_cast<int>(TraceLoops(BoundaryEdges(surface.triangles, final_sides)).size());
  bool consistent = true;  // every manifold edge run one way by one triangle, the other way by the other
  ForEachEdge(final_sides, [&](size_t i, size_t j) {
    if (j - i != 2) return;
    const Triangle& t = surface.triangles[final_sides[i].triangle];
    const Triangle& u = surface.triangles[final_sides[i + 1].triangle];
    const int k = final_sides[i].k, m = final_sides[i + 1].k;
    if (t[k] == u[m]) consistent = false;
  });
  report.closed = report.boundary_edges == 0 && report.non_manifold_edges == 0 && consistent;
  if (report.closed) {
    double volume = 0.0;
    Vec3 first;
    Mat3 second;
    PartMoments(surface, &volume, &first, &second);
    report.volume = volume;
  }
  if (report_out != nullptr) *report_out = report;
  return surface;
}

MeshPart FilledCopy(const MeshPart& surface) {
  const std::vector<Side> sides = SortedSides(surface.triangles);
  const std::vector<Loop> loops = TraceLoops(BoundaryEdges(surface.triangles, sides));
  MeshPart filled = surface;
  for (const Loop& loop : loops) {
    const int c = static_cast<int>(filled.vertices.size());
    filled.vertices.push_back(LoopCentroid(loop, surface.vertices));
    for (const auto& [a, b] : loop.edges) filled.triangles.emplace_back(b, a, c);
  }
  return filled;
}

}  // namespace graspsim
