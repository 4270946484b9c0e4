// Loading a hand: a hand YAML names the URDF and adds actuation (docs/design.md section 4).
//
//   urdf: sdm.urdf              # relative to the YAML file
//   palm: palm                  # the root link (hand frame)
//   max_force: 40.0             # N
//   design: {torque_ratio: 0.6, stiffness_ratio: 0.6}   # optional; sets the non-root joints
//   joints:
//     f1_proximal: {moment_arm: 0.010, stiffness: 0.25, rest_deg: -35, damping: 0.002}
//     f1_distal: {rest_deg: 45}  # moment_arm/stiffness from the design ratios
//
// or, instead of `urdf` and `palm`, `graspit: robot.xml`, a GraspIt! robot (core/graspit_io.h)
// whose actuation the `joints` entries (all optional) complete or override.
#pragma once

#include <string>
#include <vector>

#include "core/hand.h"
#include "core/urdf_io.h"  // LoadUrdf, ParseUrdf: the URDF part of a hand
#include "core/warnings.h"

namespace graspsim {

// Throws InputError naming the file (and the YAML line or URDF element).
// Every file read is appended to `files_read` when not null; warnings (GraspIt! robots) go to `warn`.
Hand LoadHand(const std::string& yaml_path, std::vector<std::string>* files_read = nullptr,
              const WarningSink& warn = {});

}  // namespace graspsim
