name: &n a
hand: hands/sdm.yaml
object: &o {mesh: box.stl, mass: 0.2}
render: {width: &w 64, height: *w}
