# flypath import: reads one animated camera (flypath's src/blender/scripts/read_camera.py).
# Writes one record per line; numbers as Python's repr (exact), text (names, messages) as
# JSON strings, so that no name can start a record of its own.
import json
import math
import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
dump_file, blend_file = args[0], args[1]
MAX_FRAMES = int(args[2])  # blender/camera_import.h's kMaxImportFrames
wanted = args[3] if len(args) > 3 else ""
lines = []


def finish():
    with open(dump_file, "w") as f:
        f.write("\n".join(lines) + "\n")
    sys.exit(0)


def fail(message):
    lines.append("error " + json.dumps(message))
    finish()


def num(v):
    return repr(float(v))


if not bpy.data.filepath or os.path.realpath(bpy.data.filepath) != os.path.realpath(blend_file):
    fail("Blender could not open it as a .blend file")
scene = bpy.context.scene
cameras = sorted(o.name for o in scene.objects if o.type == 'CAMERA')
if wanted:
    obj = scene.objects.get(wanted)
    if obj is None or obj.type != 'CAMERA':
        fail("scene '%s' has no camera named '%s' (cameras: %s)"
             % (scene.name, wanted, ", ".join(cameras) or "none"))
elif scene.camera is not None and scene.camera.type == 'CAMERA':
    obj = scene.camera
elif len(cameras) == 1:
    obj = scene.objects[cameras[0]]
else:
    fail("scene '%s' has no active camera; name one with --camera (cameras: %s)"
         % (scene.name, ", ".join(cameras) or "none"))
camera = obj.data
if camera.type != 'PERSP':
    fail("camera '%s' is %s; flypath cameras are perspective" % (obj.name, camera.type))

render = scene.render
width = round(render.resolution_x * render.resolution_percentage / 100)
height = round(render.resolution_y * render.resolution_percentage / 100)
aspect = width * render.pixel_aspect_x / (height * render.pixel_aspect_y)
lines.append("scene %s %d %d" % (num(render.fps / render.fps_base), width, height))


def horizontal_fov():
    fit = camera.sensor_fit
    if fit == 'AUTO':
        # Blender fits sensor_width to the larger side.
        if aspect >= 1:
            return math.degrees(camera.angle_x)
        return math.degrees(2 * math.atan(math.tan(camera.angle_x / 2) * aspect))
    if fit == 'HORIZONTAL':
        return math.degrees(camera.angle_x)
    return math.degrees(2 * math.atan(math.tan(camera.angle_y / 2) * aspect))


mode = obj.rotation_mode
rotation_path = {"QUATERNION": "rotation_quaternion",
                 "AXIS_ANGLE": "rotation_axis_angle"}.get(mode, "rotation_euler")


def curves(id_data):
    data = id_data.animation_data
    return list(data.action.fcurves) if data is not None and data.action is not None else []


object_curves = curves(obj)
lens_curves = [c for c in curves(camera) if c.data_path == "lens"]
location_curves = [c for c in object_curves if c.data_path == "location"]
rotation_curves = [c for c in object_curves if c.data_path == rotation_path]
for c in object_curves + curves(camera):
    if c not in location_curves + rotation_curves + lens_curves:
        lines.append("note " + json.dumps("%s[%d] is animated, which a path cannot carry"
                                          % (c.data_path, c.array_index)))
if camera.shift_x != 0 or camera.shift_y != 0:
    lines.append("note " + json.dumps("the lens shift (%g, %g) cannot be carried"
                                      % (camera.shift_x, camera.shift_y)))

world_only = (obj.parent is not None or len(obj.constraints) > 0 or
              (obj.animation_data is not None and len(obj.animation_data.drivers) > 0) or
              tuple(obj.delta_location) != (0, 0, 0) or tuple(obj.delta_scale) != (1, 1, 1) or
              tuple(obj.delta_rotation_euler) != (0, 0, 0) or
              tuple(obj.delta_rotation_quaternion) != (1, 0, 0, 0))
lines.append("camera %s %s" % (mode, "world" if world_only else "channels"))
lines.append("name " + json.dumps(obj.name))


def kinds(group):
    found = sorted({p.interpolation for c in group for p in c.keyframe_points})
    return ",".join(found) if found else "-"


lines.append("interpolation %s %s %s" % (kinds(location_curves), kinds(rotation_curves),
                                        kinds(lens_curves)))

frames = sorted({p.co.x for c in location_curves + rotation_curves + lens_curves
                 for p in c.keyframe_points})
if len(frames) < 2:
    frames = [float(scene.frame_start), float(scene.frame_end)]
if not all(math.isfinite(f) for f in frames):
    fail("camera '%s' has a key at a frame that is not a finite number" % obj.name)
if frames[-1] <= frames[0]:
    fail("camera '%s' has no animation and the scene's frame range is one frame" % obj.name)
# Every whole frame between the first key and the last is read below: refuse a range too
# long to walk before walking it.
if frames[-1] - frames[0] > MAX_FRAMES:
    fail("camera '%s' is keyed from frame %s to %s, more than the %d frames import reads"
         % (obj.name, num(frames[0]), num(frames[-1]), MAX_FRAMES))


def finite(values, f):
    if not all(math.isfinite(v) for v in values):
        fail("camera '%s' has a value that is not a finite number at frame %s: %s"
             % (obj.name, num(f), ", ".join(num(v) for v in values)))
    return values


def set_frame(f):
    whole = math.floor(f)
    scene.frame_set(int(whole), subframe=f - whole)


for f in frames:
    set_frame(f)
    if world_only:
        location = obj.matrix_world.translation
        rotation = list(obj.matrix_world.to_quaternion())
    else:
        location = obj.location
        if mode == 'QUATERNION':
            rotation = list(obj.rotation_quaternion)
        elif mode == 'AXIS_ANGLE':
            rotation = list(obj.matrix_basis.to_quaternion())
        else:
            rotation = [math.degrees(a) for a in obj.rotation_euler] + [0.0]
    values = finite([f, *location, *rotation, horizontal_fov()], f)
    lines.append("key " + " ".join(num(v) for v in values))

for f in range(math.ceil(frames[0]), math.floor(frames[-1]) + 1):
    scene.frame_set(f)
    m = obj.matrix_world.normalized()
    values = [*m.translation] + [m[r][c] for c in range(3) for r in range(3)]
    values = finite(values + [horizontal_fov()], f)
    lines.append("frame %d " % f + " ".join(num(v) for v in values))
finish()
