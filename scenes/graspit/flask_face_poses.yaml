# Twelve grasps of GraspIt!'s flask for its harvardHand, written in GraspIt!'s conventions: the
# robot's own frame in the flask's frame as a world file's <fullTransform> "(qw qx qy qz)[x y z]",
# in mm. For each face of the flask's bounding box (centre 0.15 0.05 33.4 mm, half sizes 68.25
# 68.2 103.5 mm) the robot's +x (harvardHand.xml's <approachDirection>) points at the box centre
# from 150 mm outside the face, at two rolls about it; `advance` moves the hand to first contact,
# as GraspIt!'s findInitialContact does. Run with
#   GRASPIT=... simulate --scene scenes/graspit/flask.yaml --poses scenes/graspit/flask_face_poses.yaml
frame: graspit
advance: true
poses:
  - {id: 0, transform: "(0 0 1 0)[218.4 0.05 33.4]"}                 # from +x, roll 0
  - {id: 1, transform: "(0 0 0.707107 -0.707107)[218.4 0.05 33.4]"}  # from +x, roll 90
  - {id: 2, transform: "(1 0 0 0)[-218.1 0.05 33.4]"}
  - {id: 3, transform: "(0.707107 0.707107 0 0)[-218.1 0.05 33.4]"}
  - {id: 4, transform: "(0.5 0.5 -0.5 -0.5)[0.15 218.25 33.4]"}
  - {id: 5, transform: "(0 0.707107 -0.707107 0)[0.15 218.25 33.4]"}
  - {id: 6, transform: "(0.5 0.5 0.5 0.5)[0.15 -218.15 33.4]"}
  - {id: 7, transform: "(0 0.707107 0.707107 0)[0.15 -218.15 33.4]"}
  - {id: 8, transform: "(0.5 0.5 0.5 -0.5)[0.15 0.05 286.9]"}       # from above
  - {id: 9, transform: "(0 0.707107 0 -0.707107)[0.15 0.05 286.9]"}
  - {id: 10, transform: "(-0.5 0.5 0.5 0.5)[0.15 0.05 -220.1]"}     # from below
  - {id: 11, transform: "(0.707107 0 -0.707107 0)[0.15 0.05 -220.1]"}
