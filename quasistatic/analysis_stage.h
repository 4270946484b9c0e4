// The quasistatic stage of one candidate (docs/design.md section 8), the one every caller uses
// (the simulate pipeline, the fidelity variants, the design sweep, the Python module and the
// benchmarks): the placement (core/placement.h), Algorithm 1 (grasp_analysis.h) and, for a
// stable grasp under pose samples, its pose robustness (pose_robustness.h).
#pragma once

#include "core/actuation.h"
#include "core/candidates.h"
#include "core/placement.h"
#include "core/run_options.h"
#include "core/scene.h"
#include "quasistatic/grasp_analysis.h"

namespace graspsim {

struct CandidateAnalysis {
  Placement placement;  // the placement both analyses start from
  QsResult result;      // `seconds` covers the placement, Algorithm 1 and the pose robustness
};

// Place(scene, candidate) then AnalyzePlaced.
CandidateAnalysis AnalyzeCandidate(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                                   const Actuation& actuation, QsWorkspace* workspace);

// Algorithm 1 from an existing placement of `candidate` (a run's own, reused by the fidelity
// variants and the design sweep), then the pose robustness when the result is stable and
// options has pose samples (robustness stays -1 otherwise). `seconds` covers both.
QsResult AnalyzePlaced(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                       const Placement& placement, const Actuation& actuation, QsWorkspace* workspace);

}  // namespace graspsim
