# The GraspIt!-style cube object and two-finger hand: a small scene for the end-to-end test.
name: graspit_cube
hand: ../two_finger.yaml
object: {graspit: cube.xml}
planner: {spacing: 0.02, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 5}
render: {width: 400, height: 300}
