# The paper's phone with the SDM-like hand (Table II). Parameters are calibrated once for all
# five objects (see README, "Parameters"); never per object. The grid spacing is the
# sampling density only: chosen so the candidate count is near the paper's #G for this object.
name: phone
hand: hands/sdm.yaml
object: {mesh: objects/phone.obj, mass: 0.50}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.025, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 10}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 800, height: 600}
