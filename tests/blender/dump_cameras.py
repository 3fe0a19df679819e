# Run by tests/blender_export_test.cpp inside one Blender process:
#   blender -b --factory-startup --python dump_cameras.py -- OUT_DIR WIDTH HEIGHT \
#       [--camera-script cam.py] [--gltf cam.gltf FPS] [--chan cam.chan FPS FIRST LAST]
# For each input it builds a camera in a fresh scene the way a user would (the export
# script; Blender's own glTF and .chan importers) and writes OUT_DIR/<kind>.csv, the
# camera's pose per frame (camera_csv.py).
import os
import runpy
import sys

import addon_utils
import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from camera_csv import write_poses  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
out_dir, width, height = args[0], int(args[1]), int(args[2])
rest = args[3:]


def fresh_scene(fps=None):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.resolution_x = width
    scene.render.resolution_y = height
    scene.render.resolution_percentage = 100
    if fps is not None:
        scene.render.fps = fps
        scene.render.fps_base = 1.0
    return scene


def dump(scene, obj, kind, first, last):
    write_poses(scene, obj, os.path.join(out_dir, kind + ".csv"), first, last, width, height)


while rest:
    option = rest.pop(0)
    if option == "--camera-script":
        script = rest.pop(0)
        scene = fresh_scene()
        saved_argv = sys.argv
        sys.argv = [saved_argv[0], "--"]
        runpy.run_path(script, run_name="__main__")
        sys.argv = saved_argv
        obj = bpy.data.objects["flypath_camera"]
        with open(os.path.join(out_dir, "blender-scene.txt"), "w") as f:
            f.write("fps %d fps_base %r frames %d %d size %d %d camera %s fit %s\n" % (
                scene.render.fps, scene.render.fps_base, scene.frame_start, scene.frame_end,
                scene.render.resolution_x, scene.render.resolution_y, scene.camera.name,
                obj.data.sensor_fit))
        dump(scene, obj, "blender", scene.frame_start, scene.frame_end)
    elif option == "--gltf":
        path, fps = rest.pop(0), int(rest.pop(0))
        scene = fresh_scene(fps)
        bpy.ops.import_scene.gltf(filepath=path)
        obj = next(o for o in bpy.data.objects if o.type == 'CAMERA')
        action = obj.animation_data.action
        first, last = (round(v) for v in action.frame_range)
        dump(scene, obj, "gltf", first, last)
    elif option == "--chan":
        path, fps = rest.pop(0), int(rest.pop(0))
        first, last = int(rest.pop(0)), int(rest.pop(0))
        scene = fresh_scene(fps)
        addon_utils.enable("io_anim_nuke_chan")
        camera = bpy.data.objects.new("chan_camera", bpy.data.cameras.new("chan_camera"))
        scene.collection.objects.link(camera)
        bpy.context.view_layer.objects.active = camera
        # The sensor flypath's note names: 36 mm wide, in the picture's proportions.
        bpy.ops.import_scene.import_chan(filepath=path, rotation_order='XYZ', z_up=True,
                                         sensor_width=36.0, sensor_height=36.0 * height / width)
        dump(scene, camera, "chan", first, last)
    else:
        raise SystemExit("dump_cameras: unknown option " + option)
