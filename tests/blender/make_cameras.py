# Run by tests/blender_import_test.cpp:
#   blender -b --factory-startup --python make_cameras.py -- OUT.blend OUT_DIR
# Builds a scene with two animated cameras, saves it, and writes each camera's own
# per-frame poses (camera_csv.py) as OUT_DIR/<camera>.csv, which flypath import's
# result is checked against.
#   euler_cam   rotation_mode XYZ, LINEAR keys (a pitch past 60 degrees, a roll, a yaw
#               sweep of 340 degrees), constant 35 mm lens: the scene's camera.
#   bezier_cam  rotation_mode QUATERNION, Blender's default BEZIER keys, the lens keyed
#               50 -> 20 -> 35 mm: what a path cannot carry exactly.
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from camera_csv import write_poses  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
blend_file, out_dir = args
WIDTH, HEIGHT = 200, 150

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.resolution_x = WIDTH
scene.render.resolution_y = HEIGHT
scene.render.resolution_percentage = 100
scene.render.fps = 25
scene.frame_start = 1
scene.frame_end = 48


def camera(name):
    obj = bpy.data.objects.new(name, bpy.data.cameras.new(name))
    scene.collection.objects.link(obj)
    return obj


euler_cam = camera("euler_cam")
euler_cam.rotation_mode = 'XYZ'
euler_cam.data.lens = 35.0
for frame, location, degrees in [
        (1, (0, -8, 1.5), (90, 0, 10)),
        (13, (3, -5, 2.5), (20, 25, 90)),       # pitched 70 degrees down, rolled 25
        (30, (4, 1, 4), (150, -10, 250)),        # looking up past 60
        (48, (-2, 3, 1), (95, 5, 350))]:         # yaw swept from 10 to 350
    euler_cam.location = location
    euler_cam.rotation_euler = [math.radians(d) for d in degrees]
    euler_cam.keyframe_insert("location", frame=frame)
    euler_cam.keyframe_insert("rotation_euler", frame=frame)
for curve in euler_cam.animation_data.action.fcurves:
    for point in curve.keyframe_points:
        point.interpolation = 'LINEAR'

bezier_cam = camera("bezier_cam")
bezier_cam.rotation_mode = 'QUATERNION'
for frame, location, axis_angle, lens in [
        (1, (0, -8, 1.5), (90, (1, 0, 0)), 50.0),
        (20, (4, -4, 3), (60, (0.6, 0.2, 0.5)), 20.0),
        (40, (2, 2, 5), (120, (0.3, -0.4, 0.8)), 35.0)]:
    angle, axis = axis_angle
    norm = math.sqrt(sum(a * a for a in axis))
    s = math.sin(math.radians(angle) / 2) / norm
    bezier_cam.location = location
    bezier_cam.rotation_quaternion = (math.cos(math.radians(angle) / 2),
                                      axis[0] * s, axis[1] * s, axis[2] * s)
    bezier_cam.data.lens = lens
    bezier_cam.keyframe_insert("location", frame=frame)
    bezier_cam.keyframe_insert("rotation_quaternion", frame=frame)
    bezier_cam.data.keyframe_insert("lens", frame=frame)

scene.camera = euler_cam
bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(blend_file))
write_poses(scene, euler_cam, os.path.join(out_dir, "euler_cam.csv"), 1, 48, WIDTH, HEIGHT)
write_poses(scene, bezier_cam, os.path.join(out_dir, "bezier_cam.csv"), 1, 40, WIDTH, HEIGHT)
