name: f
hand: hands/none.yaml
object: {mesh: none.obj, mass: 0.2}
