name: k
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2}
render: {? [width] : 64}
