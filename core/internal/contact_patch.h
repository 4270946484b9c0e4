// The contact patch of a link shape touching a convex object part (internal: used by
// core/collision.cc; docs/design.md section 5, "Contacts"). Where the two touch along a face or
// an edge, the contact is the polygon in which their touching features overlap, and the patch is
// that polygon's corners, each a contact with the pair's normal; a pair touching at a vertex (or
// crossing edges) stays its one closest point. Plain geometry on point sets, object frame.
#pragma once

#include <vector>

#include "core/collision.h"
#include "core/types.h"

namespace graspsim::internal {

struct PatchOptions {
  double tolerance{1e-4};  // m: a point within this of the other shape's supporting plane touches
  double spacing{0.002};   // m: patch corners closer than this to one already taken are merged
  int max_points{8};       // at most this many corners per pair, the extreme ones
};

// The patch of one touching pair. `link_points`: points of the link shape whose convex hull is the
// shape, or contains every point of it that can lie flat on a plane of normal `closest.normal`
// (a box's corners, a hull's vertices, a cylinder's rim points and the ends of its generator
// facing the normal); `object_points`: the part's vertices; `closest`: the pair's closest points
// (normal from the hand into the object). Each feature is the set of its points within
// `tolerance` of the other shape's supporting plane (normal `closest.normal`); both are projected
// on that plane, their convex hulls (point, segment or polygon) intersected, and the intersection's
// corners lifted onto the object's feature (contact points) and the link's (link points). Returns
// `closest` alone when the intersection has fewer than two corners `spacing` apart.
std::vector<ContactPoint> ContactPatch(const std::vector<Vec3>& link_points, const std::vector<Vec3>& object_points,
                                       const ContactPoint& closest, const PatchOptions& options);

}  // namespace graspsim::internal
