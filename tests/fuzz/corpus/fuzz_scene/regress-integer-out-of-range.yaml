name: i
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2}
contact: {friction_edges: 1e300}
