# A 60 mm, 200 g box and the SDM-like hand: small scene for end-to-end tests.
name: box
hand: ../../../scenes/hands/sdm.yaml
object: {mesh: box.obj, mass: 0.2}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.02, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 5}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 400, height: 300}
