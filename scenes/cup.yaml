# A thick-walled cup with a cavity (scenes/objects/cup_surface.obj: one welded, closed surface)
# with the SDM-like hand. Every physical parameter is that of the paper's five scenes (see README,
# "Parameters"); the grid spacing is the sampling density only, as for the mug-sized objects.
name: cup
hand: hands/sdm.yaml
object: {mesh: objects/cup_surface.obj, mass: 0.20}
contact: {friction: 1.0, friction_edges: 8}
quasistatic: {tendon_force: 40.0, unbalanced_threshold: 1.0, epsilon_min: 0.05}
planner: {spacing: 0.025, rolls_deg: [0, 90], faces: [+x, -x, +y, -y, +z, -z], top: 10}
dynamics: {timestep: 0.001, close_time: 1.0, hold_time: 1.5, support: virtual}
render: {width: 800, height: 600}
