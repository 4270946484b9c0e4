// The order of the stable grasps (docs/design.md section 8 and section 14, "The review model").
#pragma once

#include <vector>

#include "core/run_options.h"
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

// The robust ranking (planner.ranking robust): by the larger weight margin (every negative margin,
// not computed, counts as the same, so the key drops out when none is computed), then the larger
// robustness (likewise), then the larger epsilon, each compared exactly; equal keys keep the
// order of RankStable(results, by_force).
void RankStableRobust(const std::vector<const QsResult*>& results, bool by_force, std::vector<int>* stable);

// The quasi-dynamic model's ranking (planner.ranking model under quasistatic.model quasidynamic):
// its stable grasps are the firm holds, ordered by the larger GWS epsilon, then the smaller hold
// motion (quality), then the index.
void RankQuasidynamic(const std::vector<const QsResult*>& results, std::vector<int>* stable);

// The top grasps: the indices of the stable results (IsStable) in the order quasistatic.model
// (and its ranking_keys) and planner.ranking give, at most planner.top of them.
std::vector<int> TopStable(const QuasistaticOptions& quasistatic, const PlannerOptions& planner,
                           const std::vector<const QsResult*>& results);

}  // namespace graspsim
