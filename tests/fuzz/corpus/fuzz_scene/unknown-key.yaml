name: u
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2}
planer: {top: 3}
