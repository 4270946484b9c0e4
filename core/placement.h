// The one placement stage (docs/design.md sections 6 and 12): the hand in its rest posture
// advances along its approach until the first contact of any link (paper section IV-A). The
// quasistatic analysis and the dynamic check both start from the placement it returns.
#pragma once

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/collision.h"

namespace graspsim {

struct Placement {
  bool contact{false};            // false: no link touched the object within reach (or it penetrates)
  bool penetrates{false};         // a given pose (analysed where it is) puts a link inside the object
  Pose palm_in_object{Pose::Identity()};  // palm frame in the object frame (at first contact)
  VecX q;                         // joint angles the hand is placed in (its rest posture)
  double travel{0.0};             // distance advanced from the candidate's start (m)
  int first_link{-1};             // the link that touched first (-1: none; a given pose may touch nothing)
  bool posture_given{false};      // q is a given pose's start posture: the springs rest there
};

// The gap the placement leaves between the first link and the object: half the contact
// tolerance (quasistatic.contact_tolerance, m), so that the first link is in contact (m).
inline double PlacementGap(double contact_tolerance) { return 0.5 * contact_tolerance; }

// Advances the rest-posture hand from candidate.start along its +z by conservative advancement
// on distances until a link is within PlacementGap(contact_tolerance); contact = false when
// nothing is touched within reach or the start already penetrates. `contact_tolerance` is
// quasistatic.contact_tolerance (m), for both analyses.
//
// A given pose (candidate.given, docs/design.md section 6) is placed in its own posture: where it
// is (contact = true whether or not a link touches; penetrates = true, contact = false, when a link
// is deeper than the gap less a quarter tolerance inside the object), or with `advance` along
// candidate.approach from where it is, backed off first along the approach until clear of the
// object's bounding box when it starts in penetration (GraspIt!'s findInitialContact).
Placement Place(const Scene& scene, const Candidate& candidate, double contact_tolerance, CollisionWorld* world);

// The actuation a placement closes with: `actuation`, with the rest angles at the given start
// posture when placement.posture_given (the pre-shape a planner gives: the springs rest there, so
// that the hand holds it with no tendon force).
Actuation PlacedActuation(const Actuation& actuation, const Placement& placement);

// A placement given directly: the palm at `palm_in_object`, the hand at rest (tests, poses of
// the user's own).
Placement PlacementAt(const Scene& scene, const Pose& palm_in_object);

}  // namespace graspsim
