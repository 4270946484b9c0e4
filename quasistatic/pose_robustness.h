// Robustness of a grasp to errors in the palm pose (docs/design.md section 14, "Pose error"): the
// share of a fixed set of perturbed palm poses from which Algorithm 1, placement included, still
// ends stable.
#pragma once

#include <vector>

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/geometry.h"
#include "core/placement.h"
#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"

namespace graspsim {

// One perturbation of the palm, in the palm frame: a translation (m) and a rotation vector (rad)
// about the palm origin.
struct PosePerturbation {
  Vec3 translation{Vec3::Zero()};
  Vec3 rotation{Vec3::Zero()};
};

// The deterministic set of `count` perturbations: antithetic pairs u, -u of the Halton points
// 1, 2, ... in bases 2, 3, 5, 7, 11, 13 mapped to [-1, 1]^6, scaled per component by
// `max_translation` (m; x, y, z) and `max_angle` (rad; rotation vector x, y, z). Every component
// lies within its bound; for an even count the set is symmetric (it holds -s for every s).
std::vector<PosePerturbation> PoseSamples(int count, double max_translation, double max_angle);

// `palm` moved by `p` in its own frame: palm * [exp(p.rotation), p.translation].
Pose PerturbPalm(const Pose& palm, const PosePerturbation& p);

// The share of the pose samples (options.pose_samples resolved by the model, pose_error_mm,
// pose_error_deg) for which the candidate re-placed from the perturbed palm pose and closed again
// is stable. Each perturbed palm pose is backed off along its own +z by the placement's travel
// plus the candidate's standoff, then Place advances it to first contact, as for the candidate
// itself. -1 when the model has no pose samples or the placement no contact.
double PoseRobustness(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                      const Placement& placement, const Actuation& actuation, QsWorkspace* workspace);

}  // namespace graspsim
