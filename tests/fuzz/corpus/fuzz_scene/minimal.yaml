name: m
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.1}
