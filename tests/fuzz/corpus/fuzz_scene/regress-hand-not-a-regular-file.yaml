name: z
hand: /dev/zero
object: {mesh: box.stl, mass: 0.2}
