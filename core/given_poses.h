// Grasps a user or another planner gives (docs/design.md section 6, "Given poses"): one palm pose,
// or a pose list file, as candidates analysed and checked as the bounding box's are.
//
// A pose list is CSV (a header of `id, x, y, z, qw, qx, qy, qz`, optional `approach_x`,
// `approach_y`, `approach_z`, `advance` and one column per joint name, radians), or JSON / YAML:
//   {frame: palm | graspit, advance: false,
//    poses: [{id: 3, pose: [x, y, z, qw, qx, qy, qz] | matrix: 4 x 4 rows | transform: "(w x y z)[x y z]",
//             joints: {name: rad, ...} | [rad, ...], approach: [x, y, z], advance: true}, ...]}
// Frame `palm` (the default): the palm frame in the object frame, metres. Frame `graspit`: a
// GraspIt! robot's own frame in the object frame as GraspIt!'s world files write it, mm
// (`transform` is its <fullTransform> text), converted to the palm frame by the hand's
// base_in_palm (core/hand.h). Ids are unique non-negative integers; a row without one takes its
// index in the file.
#pragma once

#include <string>
#include <vector>

#include "core/candidates.h"
#include "core/scene.h"
#include "core/warnings.h"

namespace graspsim {

// Where a pose comes from, for messages: the file (or "--pose") and its line (-1: none).
struct PoseSource {
  std::string file;
  int line{-1};
};

// A given pose as a candidate: `palm_in_object` a rigid transform, `posture` empty (the rest
// posture) or one angle per joint within its limits, `approach` zero (the palm's +z) or the
// direction to advance along. Throws InputError naming the source for a posture of the wrong size
// or beyond a limit, or an approach that is not finite and non-zero.
Candidate GivenCandidate(const Scene& scene, int id, const Pose& palm_in_object, const VecX& posture,
                         const Vec3& approach, bool advance, const PoseSource& source);

// "x y z qw qx qy qz" (metres, a unit quaternion) as a pose. Throws InputError naming the source
// for a count other than seven, a number that does not read or is not finite, or a quaternion
// whose norm is off 1 by more than kQuaternionTolerance (within it, it is normalised).
Pose PoseFromText(const std::string& text, const PoseSource& source);
Pose PoseFromXyzQuat(const std::vector<double>& v, const PoseSource& source);
inline constexpr double kQuaternionTolerance = 1e-3;

// A 4 x 4 row-major matrix as a pose: its rotation orthonormal within kQuaternionTolerance (then
// made exactly so), det +1, its last row 0 0 0 1.
Pose PoseFromMatrix(const std::vector<std::vector<double>>& rows, const PoseSource& source);

// GraspIt!'s "(qw qx qy qz)[x y z]" (<fullTransform>, mm) as a pose in metres.
Pose PoseFromGraspitTransform(const std::string& text, const PoseSource& source);

// The palm frame in the object frame from a robot's own frame there (GraspIt!'s robot pose).
Pose PalmFromBase(const Hand& hand, const Pose& base_in_object);
// The same from that frame with its translation in GraspIt!'s millimetres.
Pose PalmFromBaseInMillimetres(const Hand& hand, Pose base_in_object_mm);

// Reads a pose list (CSV by its .csv extension, else JSON / YAML); `advance` is the default for
// poses that do not say. Throws InputError naming the file and line for anything it cannot read,
// an unknown column or key, an id given twice or a pose that is not rigid; warns (`warn`) for a
// palm farther from the object's bounding box than the hand reaches.
std::vector<Candidate> ReadPoseList(const std::string& path, const Scene& scene, bool advance,
                                    const WarningSink& warn);

// The warning for a given palm far from the object (empty when it is within the hand's reach).
std::string FarPoseWarning(const Scene& scene, const Candidate& candidate, const PoseSource& source);

}  // namespace graspsim
