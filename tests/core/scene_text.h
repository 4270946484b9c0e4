// Scene texts shared by the scene-parameter tests of core and tools.
#pragma once

#include <string>

#include "tests/core/test_util.h"

namespace graspsim::test {

// Every key of every parameter section, each set to a value other than its default.
inline const char* kAllKeys = R"(contact: {friction: 0.7, friction_edges: 6}
quasistatic: {tendon_force: 30, unbalanced_threshold: 0.5, epsilon_min: 0.02, contact_tolerance: 0.0002,
  model: review, ranking_keys: force, outcome_order: links_first, closing_threshold: weight,
  threshold_weight_fraction: 0.5, palm_contacts: ignored, blocking: opposing, patches: on, slip: settle, weight: on,
  weight_contact_stiffness: 20000, weight_residual: supported, pose_samples: 8, pose_error_mm: 3, pose_error_deg: 2}
planner: {spacing: 0.03, rolls_deg: [0, 45, 90], faces: [+x, -z], top: 3, standoff: 0.03, ranking: robust}
dynamics: {timestep: 0.002, close_time: 0.8, ramp_time: 0.3, hold_time: 1.0, support: table, solver_iterations: 20,
           joint_damping: 0.004, engine: mujoco, early_end: false, early_end_closing: false, hold_test: directions}
render: {width: 320, height: 240}
)";

inline std::string SceneText(const std::string& extra) {
  return "name: test\nhand: " + SourcePath("scenes/hands/sdm.yaml") + "\nobject: {mesh: " +
         SourcePath("tests/data/scenes/box.obj") + ", mass: 0.2}\n" + extra;
}

}  // namespace graspsim::test
