# GraspIt!'s flask (flask.yaml's scene) with GraspIt!'s SDM hand actuated as its own file gives it
# (hands/harvard_graspit_own.yaml); docs/measurements/quasidynamic.md measures it.
# Run parameters: the shipped scenes' (../flask.yaml), the grid spacing that scene's.
name: graspit_flask_own
hand: ../hands/harvard_graspit_own.yaml
object: {graspit: $GRASPIT/models/objects/flask.xml}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.025, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 10}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 800, height: 600}
