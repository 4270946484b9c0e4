name: b
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: -1}
contact: {friction: .nan, friction_edges: 2.5}
