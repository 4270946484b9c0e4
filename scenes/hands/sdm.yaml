# SDM-like hand: actuation the URDF cannot say (docs/design.md sections 3-4).
# One tendon force alpha drives all eight joints (a differential: a stopped finger does not
# stop the others): tau_j = moment_arm_j * alpha - stiffness_j * (theta_j - rest_j).
# Limits (in sdm.urdf): proximal [-40, 100] deg, distal [0, 110] deg.
# Rest posture: proximal -35 deg (splayed out), distal +45 deg relative to the proximal,
# which opens the fingertips about 143 mm apart.
# Root (proximal) joints: r = 10 mm, k = 0.25 N m/rad. The distal joints take their moment arm
# and stiffness from the design ratios: r_d = torque_ratio * r_p, k_d = stiffness_ratio * k_p.
name: sdm
urdf: sdm.urdf
palm: palm
max_force: 40.0          # N
design: {torque_ratio: 0.6, stiffness_ratio: 0.6}
joints:
  f1_proximal: {moment_arm: 0.010, stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f1_distal: {rest_deg: 45, damping: 0.002}
  f2_proximal: {moment_arm: 0.010, stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f2_distal: {rest_deg: 45, damping: 0.002}
  f3_proximal: {moment_arm: 0.010, stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f3_distal: {rest_deg: 45, damping: 0.002}
  f4_proximal: {moment_arm: 0.010, stiffness: 0.25, rest_deg: -35, damping: 0.002}
  f4_distal: {rest_deg: 45, damping: 0.002}
