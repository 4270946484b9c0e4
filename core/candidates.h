// Grasp candidates over the object's bounding box (docs/design.md section 6, paper Fig. 1).
#pragma once

#include <string>
#include <vector>

#include "core/scene.h"

namespace graspsim {

struct Candidate {
  int id{0};                      // index in the scene's candidate list; a given pose's own id
  std::string face;               // "+x", "-x", ... : the box face approached ("pose" for a given pose)
  double roll_deg{0.0};           // hand roll about the approach
  Vec3 approach{Vec3::UnitZ()};   // unit approach direction, object frame (the face's inward normal)
  Vec3 face_point{Vec3::Zero()};  // grid point on the box face, object frame
  Pose start{Pose::Identity()};   // hand (palm) frame in the object frame, outside the box
  double standoff{0.0};           // planner.standoff the start was backed off by (m); the pose
                                  // samples of quasistatic/pose_robustness.h back off by it too
  // A pose the user or another planner gave (core/given_poses.h), not one of the bounding box's:
  // `start` is that pose, `approach` the direction to advance along (the palm's +z unless given).
  bool given{false};
  bool advance{false};            // given: advance along `approach` to first contact (else analysed
                                  // where it is); the bounding box's candidates always advance
  VecX posture;                   // given: the hand's start posture (empty: its rest posture)
};

// Deterministic candidate list for the scene: for each face in planner.faces, each roll, each
// grid point (spacing planner.spacing, centred on the face), the hand placed `standoff` outside
// the box with its +z along the approach and its +x along one face axis rotated by the roll.
std::vector<Candidate> GenerateCandidates(const Scene& scene, const PlannerOptions& planner);

// The largest distance of any link vertex from the palm origin in posture q (m).
double HandReach(const Hand& hand, const VecX& q);

// The number of candidates GenerateCandidates makes (faces x rolls x grid points), counted
// without making them; a double, for counts beyond any int.
double CandidateCount(const Scene& scene, const PlannerOptions& planner);

// An object whose bounding-box diagonal is beyond this factor of the hand's span (at rest) is far
// outside the hand's reach (docs/design.md section 6, "Size bounds").
inline constexpr double kReachRatio = 10.0;

// The warning for an object far outside the hand's reach, naming both sizes; "" when within it.
std::string ReachWarning(const Hand& hand, const SceneObject& object);

}  // namespace graspsim
