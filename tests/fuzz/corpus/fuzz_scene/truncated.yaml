name: box
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2, scale: 1.0, pose: {xyz: [0, 0, 0.03], rpy_deg: [0, 0, 45]}}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40