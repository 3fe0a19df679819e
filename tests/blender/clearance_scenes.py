# Small scenes for `check --clearance` through Blender (tests/blender_clearance_test.cpp):
#   blender -b --factory-startup --python clearance_scenes.py -- KIND OUT.blend
# moving:  a ball of radius 0.25 (the twin of tests/data/clearance/moving.pov) keyed to
#          move along +x (POV-Ray's frame) at 4 units a second, from x = -4 at frame 0,
#          LINEAR, at 10 fps: it crosses the origin at frame 10 (1 s).
# hostile: a unit cube at the origin whose name holds a quote, a backslash and a newline
#          (ID names are bytes in a .blend; Python can set any UTF-8), and "HOSTILE_NAME_X"
#          after it in the file for the test to patch into a byte that is not UTF-8.
import sys

import bpy

kind, out_file = sys.argv[sys.argv.index("--") + 1:]
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = 10


def pov(x, y, z):  # POV-Ray's frame to Blender's (blender/camera_frames.h)
    return (x, z, y)


if kind == "moving":
    bpy.ops.mesh.primitive_uv_sphere_add(segments=96, ring_count=48, radius=0.25,
                                         location=pov(-4, 1, 0))
    ball = bpy.context.active_object
    ball.name = "ball"
    ball.keyframe_insert("location", frame=0)
    ball.location = pov(4, 1, 0)
    ball.keyframe_insert("location", frame=20)
    for curve in ball.animation_data.action.fcurves:
        for key in curve.keyframe_points:
            key.interpolation = 'LINEAR'
elif kind == "hostile":
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=pov(0, 0, 0))
    bpy.context.active_object.name = 'cube "it\'s"\\\nline two'
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=pov(0, 0, 10))
    bpy.context.active_object.name = "HOSTILE_NAME_X"
else:
    raise SystemExit("unknown kind " + kind)
bpy.ops.wm.save_as_mainfile(filepath=out_file, compress=False)
