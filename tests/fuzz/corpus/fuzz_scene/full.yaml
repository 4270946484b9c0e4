name: box
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2, scale: 1.0, pose: {xyz: [0, 0, 0.03], rpy_deg: [0, 0, 45]}}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05, contact_tolerance: 0.0001}
planner: {spacing: 0.02, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 5, standoff: 0.02}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual, solver_iterations: 50, joint_damping: 0.002, engine: bullet}
render: {width: 400, height: 300}
