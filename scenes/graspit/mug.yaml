# Table II's mug as GraspIt! ships it ($GRASPIT/models/objects/mug.xml: its mass, cog, inertia
# matrix and Inventor geometry, in mm and g) with GraspIt!'s SDM hand model (hands/harvard_graspit.yaml).
# Run parameters: the shipped scenes' (../mug.yaml), the grid spacing that scene's.
name: graspit_mug
hand: ../hands/harvard_graspit.yaml
object: {graspit: $GRASPIT/models/objects/mug.xml}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.025, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 10}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 800, height: 600}
