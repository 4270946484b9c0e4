// Importing a real mesh (docs/design.md section 4, "Object meshes: convex parts or one surface"):
// all parts merged into one surface, coincident vertices welded, degenerate and duplicate
// triangles dropped, faces oriented consistently and outward; a report says what was done and
// what is left (holes, non-manifold edges). FilledCopy closes the holes for mass properties.
#pragma once

#include <string>

#include "core/mesh.h"

namespace graspsim {

struct MeshRepairOptions {
  // Vertices closer than this fraction of the bounding-box diagonal are one vertex. 0 welds only
  // vertices at exactly the same position; otherwise it must lie within [1e-15, 0.1].
  double weld_tolerance{1e-6};
};

struct MeshRepairReport {
  int input_vertices{0};        // vertices of all parts as given
  int input_triangles{0};       // triangles of all parts as given
  int welded_vertices{0};       // vertices removed by welding (used vertices less welded vertices)
  int degenerate_triangles{0};  // removed: two corners welded together, or twice the area <= 1e-12 D^2
  int duplicate_triangles{0};   // removed: the same three vertices as another, in any order
  int flipped_faces{0};         // kept triangles whose winding was reversed
  int holes{0};                 // boundary loops
  int boundary_edges{0};        // edges of one triangle
  int non_manifold_edges{0};    // edges of more than two triangles
  int components{0};            // sets of triangles connected through shared edges
  bool closed{false};           // no boundary edge, no non-manifold edge, consistently oriented
  double volume{0.0};           // m^3, enclosed by the surface when closed; 0 when not

  // One line: "welded 24 vertices, 0 degenerate, 0 duplicate, 2 flipped, 1 hole,
  // 0 non-manifold edges, 1 component".
  std::string Summary() const;
  // True when welding, dropping or flipping changed anything.
  bool Repaired() const;
};

// Merges every part of `mesh` into one surface (named "surface") and repairs it:
//  1. welds vertices within options.weld_tolerance x D (D the bounding-box diagonal) by grid
//     hashing; each cluster of vertices linked by such distances becomes its lexicographically
//     smallest member (x, then y, then z);
//  2. drops degenerate triangles (two corners welded together, or twice the area <= 1e-12 D^2,
//     the sliver threshold of IsConvex) and duplicates (same three vertices, either winding; the
//     first in the canonical order below is kept);
//  3. orients the faces consistently by a breadth-first walk over manifold edges (edges of exactly
//     two triangles), then turns each such patch so that its signed volume is positive: its own
//     when it has no boundary, that of its filled copy (FilledCopy) when it has;
//  4. counts boundary loops, boundary and non-manifold edges and edge-connected components.
// The result depends only on the set of input triangles, not on their order: vertices are sorted
// lexicographically, triangles start at their smallest vertex index and are sorted; vertices no
// triangle uses are removed. `report` (may be null) receives the figures.
// Throws InputError naming `source` for a non-finite vertex or a triangle index out of range, when
// no triangle is left, and when every vertex lies within the weld tolerance of one plane ("a
// single flat sheet has no volume"). Throws std::invalid_argument for a bad weld tolerance.
MeshPart RepairSurface(const Mesh& mesh, const MeshRepairOptions& options, const std::string& source,
                       MeshRepairReport* report);

// `surface` with each boundary loop (edges of one triangle, followed in their triangles' winding)
// closed by a fan of triangles around the loop's vertex centroid, wound against the loop so that
// the fan meets the surface consistently; a surface without boundary is returned as it is.
// Centroids are appended after the surface's vertices, fan triangles after its triangles.
MeshPart FilledCopy(const MeshPart& surface);

}  // namespace graspsim
