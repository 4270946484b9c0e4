// The size of a run, estimated and bounded before any of it is allocated (docs/design.md
// section 6, "Size bounds"): a mesh in other units or a very fine planner.spacing is refused with
// what to change, not run out of memory after minutes.
#pragma once

#include <string>

#include "core/scene.h"

namespace graspsim {

// Beyond either bound a run is refused unless the caller lets it go on (simulate
// --no-size-limit, Python size_limit=False).
inline constexpr double kMaxCandidates = 1e5;
inline constexpr double kMaxEstimatedBytes = 4e9;

struct SizeEstimate {
  double candidates{0.0};       // CandidateCount
  double candidate_bytes{0.0};  // their records (candidate, placement, both analyses)
  double object_bytes{0.0};     // the object's mesh, geometry and decomposition
  double Bytes() const { return candidate_bytes + object_bytes; }
  bool WithinBounds() const { return candidates <= kMaxCandidates && Bytes() <= kMaxEstimatedBytes; }
};

SizeEstimate EstimateSize(const Scene& scene, const PlannerOptions& planner);

// One line for `simulate --check`: the counts, the memory and the bounds.
std::string SizeEstimateText(const SizeEstimate& estimate);

// InputError naming the scene file when the estimate is beyond a bound: the object's size, its
// `scale` and the `planner.spacing`, and how to go on anyway.
void CheckSize(const Scene& scene, const PlannerOptions& planner);

}  // namespace graspsim
