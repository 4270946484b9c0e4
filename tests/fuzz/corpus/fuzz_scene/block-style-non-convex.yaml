name: l
hand: hands/sdm.yaml
object:
  mesh: l_shape.stl
  mass: 0.5
  scale: 0.05
dynamics:
  support: table
planner:
  faces:
    - +z
    - -x
  rolls_deg:
    - 0
    - 45
