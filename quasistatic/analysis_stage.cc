#include "quasistatic/analysis_stage.h"

#include <chrono>

#include "quasistatic/pose_robustness.h"

namespace graspsim {
namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Algorithm 1 and the pose robustness, without the time; a given start posture is the springs' rest.
QsResult AnalyzeFrom(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                     const Placement& placement, const Actuation& actuation, QsWorkspace* workspace) {
  const Actuation placed = PlacedActuation(actuation, placement);
  QsResult result = Analyze(scene, options, placement, placed, workspace, candidate.id);
  if (IsStable(result)) result.robustness = PoseRobustness(scene, options, candidate, placement, placed, workspace);
  return result;
}

}  // namespace

CandidateAnalysis AnalyzeCandidate(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                                   const Actuation& actuation, QsWorkspace* workspace) {
  const auto t0 = std::chrono::steady_clock::now();
  CandidateAnalysis a;
  a.placement = Place(scene, candidate, options.contact_tolerance, workspace->world());
  a.result = AnalyzeFrom(scene, options, candidate, a.placement, actuation, workspace);
  a.result.seconds = Since(t0);
  return a;
}

QsResult AnalyzePlaced(const Scene& scene, const QuasistaticOptions& options, const Candidate& candidate,
                       const Placement& placement, const Actuation& actuation, QsWorkspace* workspace) {
  const auto t0 = std::chrono::steady_clock::now();
  QsResult result = AnalyzeFrom(scene, options, candidate, placement, actuation, workspace);
  result.seconds = Since(t0);
  return result;
}

}  // namespace graspsim
