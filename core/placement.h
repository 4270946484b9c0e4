// The one placement stage (docs/design.md sections 6 and 12): the hand in its rest posture
// advances along its approach until the first contact of any link (paper section IV-A). The
// quasistatic analysis and the dynamic check both start from the placement it returns.
#pragma once

#include "core/candidates.h"
#include "core/collision.h"

namespace graspsim {

struct Placement {
  bool contact{false};            // false: no link touched the object within reach
  Pose palm_in_object{Pose::Identity()};  // palm frame in the object frame (at first contact)
  VecX q;                         // joint angles the hand is placed in (its rest posture)
  double travel{0.0};             // distance advanced from the candidate's start (m)
  int first_link{-1};             // the link that touched first
};

// The gap the placement leaves between the first link and the object: half the contact
// tolerance (quasistatic.contact_tolerance, m), so that the first link is in contact (m).
inline double PlacementGap(double contact_tolerance) { return 0.5 * contact_tolerance; }

// Advances the rest-posture hand from candidate.start along its +z by conservative advancement
// on distances until a link is within PlacementGap(contact_tolerance); contact = false when
// nothing is touched within reach or the start already penetrates. `contact_tolerance` is
// quasistatic.contact_tolerance (m), for both analyses.
Placement Place(const Scene& scene, const Candidate& candidate, double contact_tolerance, CollisionWorld* world);

// A placement given directly: the palm at `palm_in_object`, the hand at rest (tests, poses of
// the user's own).
Placement PlacementAt(const Scene& scene, const Pose& palm_in_object);

}  // namespace graspsim
