// Core's FCL adapter (internal: used by core/collision.cc only): exact distances between the
// hand's convex link shapes and an object given as one triangle surface, through a bounding
// volume hierarchy (FCL's BVHModel with OBBRSS volumes). Built once per scene with the rest of
// the geometry (core/geometry.h), read-only after; FCL allows concurrent queries on one model.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "core/collision.h"
#include "core/mesh.h"
#include "core/scene.h"

namespace graspsim::internal {

class SurfaceProximity {
 public:
  // The surface (object frame, oriented outward) and the hand's link shapes, one FCL shape per
  // entry of `shape_links` / `shape_origins` built from the hand (the order of the proximity
  // role's link shapes).
  SurfaceProximity(const MeshPart& surface, const std::vector<const Shape*>& link_shapes,
                   const std::vector<int>& mesh_part_of_shape);
  ~SurfaceProximity();
  SurfaceProximity(const SurfaceProximity&) = delete;
  SurfaceProximity& operator=(const SurfaceProximity&) = delete;

  // The closest pair between link shape `shape` posed at `shape_pose` (shape frame in the object
  // frame) and the surface: point on the surface, point on the link, normal from the hand into
  // the object, signed distance (< 0 when they overlap; its depth is then only an estimate).
  // False when the query gave nothing or the distance is `bound` (m) or more: the hierarchy is
  // not searched beyond it, which makes far queries cheap.
  // `hint` (if not null) names a triangle likely to be near, -1 for none, and receives the
  // closest triangle found: the hint's own distance bounds the search from the start. The answer
  // is the unhinted one (the same triangle and points): the search visits the hierarchy in the
  // same order and only skips volumes farther than a triangle already known.
  bool Closest(int shape, const Pose& shape_pose, ContactPoint* out,
               double bound = std::numeric_limits<double>::infinity(), int* hint = nullptr) const;

  int NumTriangles() const;

  // The patch around a contact: the corners of link shape `shape` (box corners, points on a
  // cylinder's rims, a hull's vertices) within `tolerance` (m) of the surface, each as a contact
  // with the surface's closest point and normal, skipping points within `spacing` (m) of a
  // contact already in `contacts`; appended to `contacts`.
  void AddPatchPoints(int shape, const Pose& shape_pose, double tolerance, double spacing,
                      std::vector<ContactPoint>* contacts) const;

  // The surface's bounding box (object frame).
  const BoundingBox& bounds() const { return bounds_; }

 private:
  struct Model;
  std::unique_ptr<Model> model_;
  BoundingBox bounds_;
};

}  // namespace graspsim::internal
