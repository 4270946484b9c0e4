// The placement: conservative advancement of the hand along its approach, or a given pose as it is.
#include "core/placement.h"

#include <cmath>

namespace graspsim {
namespace {

// Conservative advancement from `start` along the unit `dir` in posture q, at most `reach`.
Placement Advance(const Pose& start, const Vec3& dir, const VecX& q, double reach, double contact_tolerance,
                  CollisionWorld* world) {
  const double gap = PlacementGap(contact_tolerance);
  const double tolerance = 0.25 * contact_tolerance;
  Placement result;
  result.palm_in_object = start;
  result.q = q;
  double travel = 0.0;
  int link = -1;  // the nearest link of the last step, queried first at the next (no result changes)
  for (int iter = 0; iter < 200 && travel <= reach; ++iter) {
    Pose palm = start;
    palm.translation() += travel * dir;
    world->SetHandState(palm, q);
    const double d = world->HandDistance(&link, link);
    if (!std::isfinite(d)) break;
    if (d <= gap + tolerance) {
      if (d < gap - tolerance) break;  // started in penetration: not a valid approach
      result.contact = true;
      result.palm_in_object = palm;
      result.travel = travel;
      result.first_link = link;
      return result;
    }
    // Moving by the clearance along any direction cannot cause penetration.
    travel += d - gap;
  }
  return result;
}

// A given pose: where it is, or advanced along its approach (backed off first when it penetrates).
Placement PlaceGiven(const Scene& scene, const Candidate& candidate, double contact_tolerance, CollisionWorld* world) {
  const VecX q = candidate.posture.size() > 0 ? candidate.posture : scene.hand.RestPosture();
  const double gap = PlacementGap(contact_tolerance);
  const double tolerance = 0.25 * contact_tolerance;
  world->SetHandState(candidate.start, q);
  int link = -1;
  const double d = world->HandDistance(&link);
  const bool inside = !(d >= gap - tolerance);  // NaN (no distance) counts as inside
  Placement result;
  if (!candidate.advance) {
    result.palm_in_object = candidate.start;
    result.q = q;
    result.contact = !inside;
    result.penetrates = inside;
    result.first_link = d <= gap + tolerance ? link : -1;
  } else {
    const Vec3 dir = candidate.approach.normalized();
    const BoundingBox& box = scene.object.bbox;
    // Far enough to cross the box from wherever the palm is, and back out of it.
    const double across = box.Size().norm() + (candidate.start.translation() - box.Center()).norm();
    Pose start = candidate.start;
    double back = 0.0;
    if (inside) {
      back = across + HandReach(scene.hand, q);
      start.translation() -= back * dir;
    }
    result = Advance(start, dir, q, back + across, contact_tolerance, world);
    result.travel -= back;
  }
  result.posture_given = candidate.posture.size() > 0;
  return result;
}

}  // namespace

Placement Place(const Scene& scene, const Candidate& candidate, double contact_tolerance, CollisionWorld* world) {
  if (candidate.given) return PlaceGiven(scene, candidate, contact_tolerance, world);
  // Far enough to cross the whole box from the start point.
  const double reach = (scene.object.bbox.Size().norm()) +
                       (candidate.face_point - candidate.start.translation()).norm();
  return Advance(candidate.start, candidate.start.linear().col(2), scene.hand.RestPosture(), reach,
                 contact_tolerance, world);
}

Actuation PlacedActuation(const Actuation& actuation, const Placement& placement) {
  if (!placement.posture_given) return actuation;
  Actuation placed = actuation;
  placed.rest = placement.q;
  return placed;
}

Placement PlacementAt(const Scene& scene, const Pose& palm_in_object) {
  Placement p;
  p.contact = true;
  p.palm_in_object = palm_in_object;
  p.q = scene.hand.RestPosture();
  return p;
}

}  // namespace graspsim
