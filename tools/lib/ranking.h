// The order of the stable grasps (docs/design.md section 8 and section 14, "The review model").
#pragma once

#include <vector>

#include "quasistatic/grasp_analysis.h"

namespace graspsim {

// Sorts `stable` (indices into `results`), best first.
//  - by_force false (the paper model): by quality |o| (torque over rho included), ties within
//    1e-9 N to the larger epsilon, then to the smaller closing maximum |o_f|; the order is stable.
//  - by_force true (the review model): by the final unbalanced force |o_f|, the paper's and
//    GraspIt!'s key. Forces are grouped in increasing order: a group starts at its smallest force
//    and holds every force within the QPs' stated accuracy of it (the larger final_accuracy of
//    the two, ~1e-5 F); inside a group the larger epsilon comes first, then the smaller |o|, then
//    the smaller closing maximum |o_f|, then the index.
void RankStable(const std::vector<const QsResult*>& results, bool by_force, std::vector<int>* stable);

}  // namespace graspsim
