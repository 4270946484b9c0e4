name: s
hand: [hands/sdm.yaml
object: {mesh: box.stl
