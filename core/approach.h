// Placing the hand: advance it in its rest posture along the approach until the first contact
// of any link (paper section IV-A). Shared by the quasistatic analyzer and the dynamics check.
#pragma once

#include "core/candidates.h"
#include "core/collision.h"

namespace graspsim {

struct ApproachResult {
  bool contact{false};            // false: no link touched the object within reach
  Pose palm{Pose::Identity()};    // palm frame in the object frame at first contact
  double travel{0.0};             // distance advanced from the candidate's start (m)
  int first_link{-1};             // the link that touched first
};

// `gap` (m) is left between the first link and the object.
ApproachResult Approach(const Scene& scene, const Candidate& candidate, CollisionWorld* world,
                        double gap = 0.0);

// The gap every analysis leaves: half the contact tolerance, so the first link is in contact.
inline double ApproachGap(const Scene& scene) { return 0.5 * scene.quasistatic.contact_tolerance; }

}  // namespace graspsim
