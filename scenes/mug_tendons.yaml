# The paper's mug (mug.yaml) grasped by the SDM-like hand with one tendon per finger
# (hands/sdm_tendons.yaml, each tendon at most 40 N). The tendons set the force, so there is no
# quasistatic.tendon_force; everything else is mug.yaml's, and the results equal its own.
name: mug_tendons
hand: hands/sdm_tendons.yaml
object: {mesh: objects/mug.obj, mass: 0.20}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.025, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 10}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 800, height: 600}
