"""The README's example: every candidate of the mug analysed, the best stable grasp checked in
dynamics and drawn. Run from the repository's root:

    PYTHONPATH=build/python python3 python/example.py
"""
import numpy as np

import graspsim

scene = graspsim.load_scene("scenes/mug.yaml")
cands = scene.candidates()
results = graspsim.analyze_all(scene, threads=2)  # every candidate, in C++, on 2 threads
stable = [(c, r) for c, r in zip(cands, results) if r.stable]
print(f"{scene.name}: {len(cands)} candidates, {len(stable)} stable")

# Smallest unbalanced wrench first, then the larger epsilon (the ranking of `simulate`).
c, r = min(stable, key=lambda cr: (round(cr[1].quality, 9), -cr[1].epsilon))
print(f"best: candidate {c.id} ({c.face}, roll {c.roll_deg:g}): {r.outcome}, quality {r.quality:.2g} N, "
      f"epsilon {r.epsilon:.3f}, {len(r.contacts)} contacts")
print("  first contact (mm):", (1000 * r.contacts.points[0]).round(1), "normal", r.contacts.normals[0].round(3))
print("  final joint angles (deg):", np.degrees(r.final_q).round(1))

d = graspsim.simulate(scene, c)  # Bullet, from the same placement
print(f"dynamics: {d.verdict}, moved {1000 * d.displacement:.3f} mm over the hold")

img = graspsim.render(scene, c, analysis=r, width=400, height=300)
print(f"picture: {img.shape} {img.dtype}, {np.mean(img.min(axis=2) < 250):.0%} of it not background")

try:
    graspsim.load_scene("scenes/missing.yaml")
except graspsim.InputError as e:  # a ValueError
    print("error:", e)
