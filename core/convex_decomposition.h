// Approximate convex decomposition of a non-convex closed surface (HACD), for the dynamics role of
// an object: Bullet needs convex pieces for a moving concave body. Computed once per surface and
// options, and cached on disk (docs/design.md section 10, "Convex decomposition for dynamics").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace graspsim {

struct DecompositionOptions {
  double concavity{20.0};          // HACD's concavity (its units: the bounding-box diagonal is 2000)
  int min_clusters{2};             // HACD's nClusters (a minimum)
  int max_vertices_per_hull{1000};
  bool extra_distance_points{true};
  bool face_points{true};
  std::string cache_dir;           // where decompositions are cached; empty: no cache
  // False, with a message naming the option, when a value is out of range.
  bool IsValid(std::string* error) const;
};

struct Decomposition {
  std::vector<MeshPart> hulls;     // closed convex parts, object frame, CCW outward
  double deviation{0.0};           // m: largest distance from a mesh vertex to the union's surface
  int flat_thickened{0};           // flat HACD parts (planar patches) made solid, inward
  int flat_dropped{0};             // flat HACD parts left out: without a side, or inside a part
  bool from_cache{false};
  double seconds{0.0};             // compute or load time (s)
};

// Decomposes `surface` (a welded triangle mesh, object frame; closed and CCW outward for the
// parts to be meaningful); throws InputError(source, ...) when the options are out of range, the
// surface is malformed (too few triangles, bad indices, non-finite coordinates), HACD fails or
// yields no part with volume. With options.cache_dir set, a valid cached result is loaded instead
// of computed; a missing or damaged cache file is (re)written. Thread-safe: HACD's own calls are
// serialised process-wide, everything else runs concurrently.
Decomposition DecomposeConvex(const MeshPart& surface, const DecompositionOptions& options,
                              const std::string& source);

// The largest deviation at which a decomposition still stands for the object's shape (docs/design.md
// section 10, "The deviation bound"): this share of the surface's bounding-box diagonal.
inline constexpr double kDeviationBoundShare = 0.05;
double DeviationBound(const MeshPart& surface);

// The warning for a decomposition beyond `bound` (m) of the surface `source`, naming both and
// what to change; "" when within it.
std::string DeviationWarning(const Decomposition& decomposition, double bound, const std::string& source);

// The cache key: 64-bit FNV-1a over the vertex and triangle counts, the vertex coordinates and
// triangle indices (their bytes, in order) and every option except cache_dir, as 16 hex digits.
// The cache file is <cache_dir>/<key>.decomp.
std::string DecompositionCacheKey(const MeshPart& surface, const DecompositionOptions& options);
std::string DecompositionCachePath(const MeshPart& surface, const DecompositionOptions& options);

// m: the largest distance from a vertex of `surface` to the surface of the union of `hulls`
// (closed convex parts): for a vertex inside hulls, the largest of its depths below each
// containing hull's boundary (the smallest distance to that hull's face planes); for a vertex
// outside every hull, its distance to the nearest hull.
double UnionSurfaceDeviation(const MeshPart& surface, const std::vector<MeshPart>& hulls);

}  // namespace graspsim
