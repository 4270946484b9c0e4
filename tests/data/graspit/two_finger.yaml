# The GraspIt!-format two-finger test hand. Its file gives the actuation (moment arms 40 mm x the
# coupling ratio, springs from <springStiffness>, rest from <restValue>); these entries override
# the moment arms and add damping.
name: two_finger
graspit: two_finger/two_finger.xml
max_force: 40.0
joints:
  chain0_joint0: {moment_arm: 0.010, damping: 0.002}
  chain0_joint1: {moment_arm: 0.006, damping: 0.002}
  chain1_joint0: {moment_arm: 0.010, damping: 0.002}
  chain1_joint1: {moment_arm: 0.006, damping: 0.002}
