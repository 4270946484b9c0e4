// The dynamic check's options, verdict names and one-shot forms.
#include "dynamics/dynamic_grasp.h"

namespace graspsim {

bool DynamicsOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = "DynamicsOptions: " + what;
    return false;
  };
  if (!(gravity >= 0.0)) return fail("gravity must be >= 0");
  if (!(held_displacement > 0.0)) return fail("held_displacement must be > 0");
  if (!(held_rotation_deg > 0.0)) return fail("held_rotation_deg must be > 0");
  if (held_min_links < 0) return fail("held_min_links must be >= 0");
  if (!(eject_displacement > 0.0)) return fail("eject_displacement must be > 0");
  if (!(drop_displacement >= held_displacement)) return fail("drop_displacement must be >= held_displacement");
  if (!(max_penetration > 0.0)) return fail("max_penetration must be > 0");
  if (!(slip_window > 0.0)) return fail("slip_window must be > 0");
  if (!(contact_distance >= 0.0)) return fail("contact_distance must be >= 0");
  if (!(support_travel > 0.0)) return fail("support_travel must be > 0");
  if (!(table_friction >= 0.0)) return fail("table_friction must be >= 0");
  if (!(solver_residual >= 0.0)) return fail("solver_residual must be >= 0");
  if (!(contact_processing_threshold >= 0.0)) return fail("contact_processing_threshold must be >= 0");
  if (!(dynamics_margin > 0.0 && dynamics_margin < 0.01)) return fail("dynamics_margin must be in (0, 0.01) m");
  if (!(settle_window > 0.0)) return fail("settle_window must be > 0");
  if (!(settle_speed >= 0.0) || !(settle_speed_change >= 0.0) || !(settle_angular_speed >= 0.0) ||
      !(settle_angular_change >= 0.0))
    return fail("settle speeds must be >= 0");
  if (!(settle_margin > 0.0 && settle_margin <= 1.0)) return fail("settle_margin must be in (0, 1]");
  if (!(settle_outside >= 1.0)) return fail("settle_outside must be >= 1");
  if (!(close_joint_speed >= 0.0)) return fail("close_joint_speed must be >= 0");
  return true;
}

const char* VerdictName(DynamicResult::Verdict verdict) {
  switch (verdict) {
    case DynamicResult::Verdict::kHeld: return "held";
    case DynamicResult::Verdict::kDropped: return "dropped";
    case DynamicResult::Verdict::kEjected: return "ejected";
    case DynamicResult::Verdict::kSimError: return "sim_error";
    case DynamicResult::Verdict::kNoContact: return "no_contact";
    case DynamicResult::Verdict::kUncertain: return "uncertain";
  }
  return "unknown";
}

DynamicResult SimulateGrasp(const Scene& scene, const Pose& palm_in_object, const DynamicsOptions& options) {
  GraspSimulator sim(scene, options);
  return sim.Simulate(palm_in_object);
}

DynamicResult SimulateCandidate(const Scene& scene, const Candidate& candidate, CollisionWorld* collision,
                                const DynamicsOptions& options) {
  GraspSimulator sim(scene, options);
  return sim.SimulateCandidate(candidate, collision);
}

}  // namespace graspsim
