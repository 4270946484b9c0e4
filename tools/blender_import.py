# A second viewer for graspsim's glTF files: Blender's own glTF importer reads a file written by
# `render -o grasp.glb` (or `render --dynamics -o run.glb`), prints what it imported and, with an
# output path, renders one picture with the Workbench engine. Blender is no dependency of graspsim
# (not in tools/setup.sh); this is a check run by hand:
#
#   blender -b --factory-startup --python tools/blender_import.py -- grasp.glb [picture.png]
#
# Exit 0 when the file imported with at least one mesh, 1 otherwise (an importer error included).
import sys

import bpy
import numpy
from mathutils import Vector

# Debian's Blender 3.4 glTF importer still uses numpy.bool, an alias NumPy 1.24 removed: restored
# here (the builtin bool, as NumPy's deprecation says), or every mesh import fails.
if "bool" not in numpy.__dict__:
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if not args:
    print("usage: blender -b --factory-startup --python tools/blender_import.py -- FILE.glb [PICTURE.png]")
    sys.exit(1)
path = args[0]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
objects = list(bpy.context.scene.objects)
meshes = [o for o in objects if o.type == "MESH"]
print("blender_import: %s: %d objects, %d meshes, %d triangles, %d materials, %d actions" % (
    path, len(objects), len(meshes),
    sum(sum(len(p.vertices) - 2 for p in o.data.polygons) for o in meshes),
    len(bpy.data.materials), len(bpy.data.actions)))
for o in sorted(objects, key=lambda o: o.name):
    print("  %-28s %-6s parent=%s" % (o.name, o.type, o.parent.name if o.parent else "-"))
for a in bpy.data.actions:
    print("  action %s: frames %.0f-%.0f, %d curves" % (a.name, a.frame_range[0], a.frame_range[1], len(a.fcurves)))
if not meshes:
    sys.exit(1)

if len(args) > 1:
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "MATERIAL"
    scene.render.resolution_x, scene.render.resolution_y = 960, 720
    scene.render.film_transparent = False
    world = bpy.data.worlds.new("white")
    world.color = (1.0, 1.0, 1.0)
    scene.world = world
    # The camera frames every mesh's bounding box from the front, a little from above and the side.
    corners = [o.matrix_world @ Vector(c) for o in meshes for c in o.bound_box]
    lo = Vector((min(c.x for c in corners), min(c.y for c in corners), min(c.z for c in corners)))
    hi = Vector((max(c.x for c in corners), max(c.y for c in corners), max(c.z for c in corners)))
    centre, radius = (lo + hi) / 2, (hi - lo).length / 2
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.location = centre + Vector((0.9, -1.6, 0.9)).normalized() * radius * 3.2
    camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera
    scene.render.filepath = args[1]
    bpy.ops.render.render(write_still=True)
    print("blender_import: rendered %s" % args[1])
