// The dynamic check's verdict names and one-shot forms.
#include "dynamics/dynamic_grasp.h"

namespace graspsim {

const char* VerdictName(DynamicResult::Verdict verdict) {
  switch (verdict) {
    case DynamicResult::Verdict::kHeld: return "held";
    case DynamicResult::Verdict::kDropped: return "dropped";
    case DynamicResult::Verdict::kEjected: return "ejected";
    case DynamicResult::Verdict::kSimError: return "sim_error";
    case DynamicResult::Verdict::kNoContact: return "no_contact";
    case DynamicResult::Verdict::kUncertain: return "uncertain";
    case DynamicResult::Verdict::kPenetrates: return "penetrates";
  }
  return "unknown";
}

DynamicResult SimulateGrasp(const Scene& scene, const RunOptions& options, const Pose& palm_in_object) {
  GraspSimulator sim(scene, options);
  return sim.Simulate(palm_in_object);
}

DynamicResult SimulateCandidate(const Scene& scene, const RunOptions& options, const Candidate& candidate,
                                CollisionWorld* collision) {
  GraspSimulator sim(scene, options);
  return sim.SimulateCandidate(candidate, collision);
}

}  // namespace graspsim
