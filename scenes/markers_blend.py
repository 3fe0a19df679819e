# Builds scenes/markers.pov's emissive balls as a Blender scene, rendered with
# Workbench so that a pixel shows exactly a ball's colour (flat lighting, object
# colours, the Standard view transform, no dither, no antialiasing, black world).
#   blender -b --factory-startup --python scenes/markers_blend.py -- scenes/markers.pov OUT.blend
# Positions change frame as everywhere in flypath: (x, y, z) in POV-Ray's frame is
# (x, z, y) in Blender's (README, "Blender").
import os
import re
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) != 2:
    raise SystemExit("usage: blender -b --factory-startup --python markers_blend.py -- "
                     "MARKERS.pov OUT.blend")
pov_file, out_file = args

number = r"\s*(-?[0-9.]+)\s*"
marker = re.compile(r"^Marker\(<" + number + "," + number + "," + number + r">," + number +
                    r",\s*<" + number + "," + number + "," + number + r">\)")
markers = []
with open(pov_file) as f:
    for line in f:
        m = marker.match(line)
        if m:
            v = [float(g) for g in m.groups()]
            markers.append(((v[0], v[1], v[2]), v[3], (v[4], v[5], v[6])))
if not markers:
    raise SystemExit("markers_blend.py: no Marker(...) lines in " + pov_file)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
for i, (centre, radius, colour) in enumerate(markers):
    x, y, z = centre
    bpy.ops.mesh.primitive_uv_sphere_add(segments=96, ring_count=48, radius=radius,
                                         location=(x, z, y))
    ball = bpy.context.active_object
    ball.name = "marker_%d" % i
    ball.color = (*colour, 1.0)

scene.render.engine = 'BLENDER_WORKBENCH'
shading = scene.display.shading
shading.light = 'FLAT'
shading.color_type = 'OBJECT'
shading.show_object_outline = False
shading.show_shadows = False
shading.show_cavity = False
shading.show_specular_highlight = False
shading.show_backface_culling = False
scene.display.render_aa = 'OFF'
world = bpy.data.worlds.new("black")
world.color = (0.0, 0.0, 0.0)
scene.world = world
scene.render.film_transparent = False
scene.render.dither_intensity = 0.0
scene.view_settings.view_transform = 'Standard'
scene.view_settings.look = 'None'
scene.view_settings.exposure = 0.0
scene.view_settings.gamma = 1.0
scene.render.image_settings.file_format = 'PNG'
scene.render.image_settings.color_mode = 'RGB'
scene.render.image_settings.color_depth = '8'
scene.render.resolution_x = 320
scene.render.resolution_y = 240
scene.render.resolution_percentage = 100
bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(out_file))
print("markers_blend.py: %d markers into %s" % (len(markers), out_file))
