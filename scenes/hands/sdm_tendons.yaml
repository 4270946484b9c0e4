# The SDM-like hand of sdm.yaml with one tendon per finger (docs/design.md section 4,
# `tendons:`): the paper's A alpha with four actuators. Each tendon passes its finger's two
# joints; under `design` the distal arm is torque_ratio x the proximal one, per tendon.
# All four pull at most 40 N, the paper's force, so this hand closes as the one-tendon
# sdm.yaml at quasistatic.tendon_force 40 N does (the ramp ends at the largest max_force).
name: sdm_tendons
urdf: sdm.urdf
palm: palm
design: {torque_ratio: 0.6, stiffness_ratio: 0.6}
tendons:
  - {name: f1, max_force: 40.0, moment_arms: {f1_proximal: 0.010}}
  - {name: f2, max_force: 40.0, moment_arms: {f2_proximal: 0.010}}
  - {name: f3, max_force: 40.0, moment_arms: {f3_proximal: 0.010}}
  - {name: f4, max_force: 40.0, moment_arms: {f4_proximal: 0.010}}
joints:
  f1_proximal: {stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f1_distal: {rest_deg: 45, damping: 0.002}
  f2_proximal: {stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f2_distal: {rest_deg: 45, damping: 0.002}
  f3_proximal: {stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f3_distal: {rest_deg: 45, damping: 0.002}
  f4_proximal: {stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f4_distal: {rest_deg: 45, damping: 0.002}
