name: t
hand: hands/sdm.yaml
object: {mesh: box.stl, mass: 0.2}
quasistatic: {tendon_force: 41}
