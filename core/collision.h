// Collision queries between hand links and the object over the scene's shared geometry
// (core/geometry.h, proximity role; Bullet's GJK/EPA inside collision.cc). A query with new
// joint angles moves the link shapes, it does not rebuild anything. One CollisionWorld per
// thread; every one of a scene shares one SceneGeometry.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"

namespace graspsim {

// A contact or closest-point pair, object frame.
struct ContactPoint {
  int link{-1};
  int part{-1};                 // object part index
  Vec3 point{Vec3::Zero()};     // on the object surface (object frame)
  Vec3 link_point{Vec3::Zero()};// on the link surface (object frame)
  Vec3 normal{Vec3::UnitZ()};   // unit, from the hand into the object (the way the link pushes)
  double distance{0.0};         // signed: > 0 apart, < 0 penetrating (m)
};

class CollisionWorld {
 public:
  // Queries over `geometry` (built for `scene`; both must outlive the world).
  CollisionWorld(const Scene& scene, std::shared_ptr<const SceneGeometry> geometry);
  // Builds the scene's geometry for this world alone.
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Places the hand: palm frame in the object frame, joint angles q.
  void SetHandState(const Pose& palm_in_object, const VecX& q);
  const std::vector<Pose>& LinkPoses() const { return link_poses_; }

  // Signed distance from `link` to the object (min over object parts and link shapes);
  // `closest` (if not null) receives the closest pair. At `max_distance` or beyond the value is
  // only known to be that far: +infinity (or the exact distance, when it was cheap to find).
  double LinkDistance(int link, ContactPoint* closest = nullptr, double max_distance = 1.0) const;
  // Min of LinkDistance over all links (the palm included); `closest_link` receives the first
  // link (by index) at that distance. A link `first` (when >= 0) is queried first, so that its
  // distance bounds the others' queries from the start; the answer is the same unless a link
  // overlaps the object (a negative distance bounds the later queries to nothing: then the
  // answer is some overlapping link's depth, as in the index order).
  double HandDistance(int* closest_link = nullptr, int first = -1) const;
  // Contact points of `link` with the object within `tolerance` (m): for convex-part objects one
  // per (link shape, object part) pair, or with `patches` the corners of each pair's contact
  // polygon (docs/design.md section 5, at most 8 per pair, 2 mm apart; a pair touching at a
  // vertex stays one point); for a surface object the closest point of each link shape and the
  // patch around it (the shape's corners within the tolerance, 2 mm apart at least).
  std::vector<ContactPoint> LinkContacts(int link, double tolerance, bool patches = false) const;
  // The closest pair of each (link shape, object part) within `tolerance` (m), for convex parts
  // and one surface alike: no patch points (LinkContacts(link, tolerance) for convex parts).
  std::vector<ContactPoint> LinkPairs(int link, double tolerance) const;

  int NumQueries() const { return num_queries_; }

 private:
  // Closest pairs of every (link shape, object part) whose bounding boxes are within bound().
  // `visit` gets the pair's closest points and its link shape's index.
  void VisitPairs(int link, const std::function<double()>& bound,
                  const std::function<void(const ContactPoint&, int shape)>& visit) const;
  // One surface: the closest pair of each of link's shapes within `tolerance`, and with `patches`
  // the patch around it (LinkContacts, LinkPairs).
  std::vector<ContactPoint> SurfaceContacts(int link, double tolerance, bool patches) const;

  std::shared_ptr<const SceneGeometry> geometry_;
  std::vector<Pose> link_poses_;
  const Hand* hand_;
  mutable int num_queries_{0};
  // One surface: per link shape, the triangle nearest at its last query (-1 before), the hint of
  // its next one (a bound that changes no answer: internal/surface_proximity.h).
  mutable std::vector<int> surface_hints_;
};

}  // namespace graspsim
