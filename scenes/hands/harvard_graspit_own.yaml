# GraspIt!'s own model of the SDM hand (harvardHand.xml in a GraspIt! installation) with the
# actuation its file gives (docs/design.md section 19): one compliant DOF, moment arms 40 mm x the
# coupling ratio (40 and 24 mm), springs 1.6 and 1.0 N m/rad. harvard_graspit.yaml is the same
# hand with the shipped hand's actuation instead. $GRASPIT is the GraspIt! folder.
name: harvard_own
graspit: $GRASPIT/models/robots/harvardHand/harvardHand.xml
max_force: 40.0          # N (the file's <maxEffort> is 60 N), as harvard_graspit.yaml
