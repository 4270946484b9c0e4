# GraspIt!'s own model of the SDM hand (harvardHand.xml in a GraspIt! installation) with the
# actuation of the shipped SDM-like hand (sdm.yaml; docs/design.md sections 3, 4 and 19).
# $GRASPIT is the GraspIt! folder (export GRASPIT=/path/to/graspit), or write the path here.
# Nothing of GraspIt! is in this repository: the robot XML, its link XMLs and their VRML/Inventor
# geometry are read from that folder.
#
# The file gives 4 chains x 2 revolute joints (joints chain<i>_joint<j>), one compliant DOF and the
# hand frame from its <approachDirection> (GraspIt!'s approach frame: +z toward the object).
# Joint values are GraspIt!'s: 0 is the file's rest (proximal theta -65 deg from the approach,
# distal flexed 45 deg), limits proximal [-30, 70] deg, distal [-30, 45] deg.
# The file's own actuation (moment arm 40 mm x coupling ratio: 40 and 24 mm; springs 1.6 and
# 1.0 N m/rad) is replaced here by the shipped hand's: proximal r = 10 mm, k = 0.25 N m/rad, the
# distal joints from the design ratios 0.6 / 0.6; remove `design` and `joints` to keep the file's.
name: harvard
graspit: $GRASPIT/models/robots/harvardHand/harvardHand.xml
max_force: 40.0          # N (the file's <maxEffort> is 60 N)
design: {torque_ratio: 0.6, stiffness_ratio: 0.6}
joints:
  chain0_joint0: {moment_arm: 0.010, stiffness: 0.25, damping: 0.002}
  chain0_joint1: {damping: 0.002}
  chain1_joint0: {moment_arm: 0.010, stiffness: 0.25, damping: 0.002}
  chain1_joint1: {damping: 0.002}
  chain2_joint0: {moment_arm: 0.010, stiffness: 0.25, damping: 0.002}
  chain2_joint1: {damping: 0.002}
  chain3_joint0: {moment_arm: 0.010, stiffness: 0.25, damping: 0.002}
  chain3_joint1: {damping: 0.002}
