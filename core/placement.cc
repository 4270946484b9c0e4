// The placement: conservative advancement of the rest-posture hand along its +z.
#include "core/placement.h"

#include <cmath>

namespace graspsim {

Placement Place(const Scene& scene, const Candidate& candidate, double contact_tolerance, CollisionWorld* world) {
  const double gap = PlacementGap(contact_tolerance);
  const VecX rest = scene.hand.RestPosture();
  const Vec3 dir = candidate.start.linear().col(2);
  // Far enough to cross the whole box from the start point.
  const double reach = (scene.object.bbox.Size().norm()) +
                       (candidate.face_point - candidate.start.translation()).norm();
  const double tolerance = 0.25 * contact_tolerance;
  Placement result;
  result.palm_in_object = candidate.start;
  result.q = rest;
  double travel = 0.0;
  for (int iter = 0; iter < 200 && travel <= reach; ++iter) {
    Pose palm = candidate.start;
    palm.translation() += travel * dir;
    world->SetHandState(palm, rest);
    int link = -1;
    const double d = world->HandDistance(&link);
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

Placement PlacementAt(const Scene& scene, const Pose& palm_in_object) {
  Placement p;
  p.contact = true;
  p.palm_in_object = palm_in_object;
  p.q = scene.hand.RestPosture();
  return p;
}

}  // namespace graspsim
