

ENGINES = {"workbench": "BLENDER_WORKBENCH", "eevee": "BLENDER_EEVEE", "cycles": "CYCLES"}


def set_samples(scene, engine, samples):
    if engine == "cycles":
        scene.cycles.samples = samples
    elif engine == "eevee":
        scene.eevee.taa_render_samples = samples


# Cycles samples a moving camera at 2^steps + 1 times over the shutter (at most 129).
MAX_CYCLES_MOTION_STEPS = 7


def read_pose(pose_file):
    """The frame's pose file (blender/render_driver.h): NAME = value lines."""
    values = {}
    with open(pose_file) as f:
        for line in f:
            if line.startswith("#") or "=" not in line:
                continue
            name, value = line.split("=", 1)
            values[name.strip()] = ast.literal_eval(value.strip())
    return values


def clear_camera_animation(obj):
    for owner in (obj, obj.data):
        if owner.animation_data is not None and owner.animation_data.action is not None:
            bpy.data.actions.remove(owner.animation_data.action)
        owner.animation_data_clear()


def add_curve(action, data_path, index, points):
    """A curve through (frame, value) points, straight between them and past the ends:
    the shutter opens half a sub-frame before the first key and closes after the last."""
    curve = action.fcurves.new(data_path, index=index)
    # Not keyframe_insert: it merges keys closer than 0.01 frames.
    curve.keyframe_points.add(len(points))
    for point, (x, y) in zip(curve.keyframe_points, points):
        point.co = (x, y)
        point.interpolation = 'LINEAR'
    curve.extrapolation = 'LINEAR'
    curve.update()


def key_camera(obj, frame, keys):
    """The camera keyed at each sub-frame (offset, location, rotation_quaternion, lens)."""
    clear_camera_animation(obj)
    action = bpy.data.actions.new("flypath_shutter")
    obj.animation_data_create().action = action
    for index in range(3):
        add_curve(action, "location", index, [(frame + k[0], k[1 + index]) for k in keys])
    for index in range(4):
        add_curve(action, "rotation_quaternion", index,
                  [(frame + k[0], k[4 + index]) for k in keys])
    lens = bpy.data.actions.new("flypath_shutter_lens")
    obj.data.animation_data_create().action = lens
    add_curve(lens, "lens", 0, [(frame + k[0], k[8]) for k in keys])


def set_motion_blur(scene, engine, obj, shutter, count):
    """The engine's own motion blur, the shutter centred on the frame (docs/blender.md,
    "Motion blur"): Cycles samples the camera at enough steps to pass its keys, EEVEE
    accumulates one step per sub-frame."""
    render = scene.render
    render.use_motion_blur = True
    render.motion_blur_shutter = shutter
    if engine == "cycles":
        scene.cycles.motion_blur_position = 'CENTER'
        obj.cycles.use_motion_blur = True
        steps = 1
        while 2 ** steps < count and steps < MAX_CYCLES_MOTION_STEPS:
            steps += 1
        obj.cycles.motion_steps = steps
    elif engine == "eevee":
        eevee = scene.eevee
        eevee.use_motion_blur = True
        eevee.motion_blur_shutter = shutter
        eevee.motion_blur_position = 'CENTER'
        eevee.motion_blur_steps = count


def set_frame_time(scene, time):
    """The scene at a fractional frame (its own animation at a sub-frame's time)."""
    whole = math.floor(time)
    scene.frame_set(int(whole), subframe=time - whole)


def render_subframes(scene, obj, frame, keys, images):
    """Workbench has no motion blur: one image per sub-frame, which flypath averages."""
    if len(images) != len(keys):
        raise SystemExit("flypath: error: frame %s has %d sub-frames but %d images to write"
                         % (frame, len(keys), len(images)))
    for key, image in zip(keys, images):
        set_frame_time(scene, int(frame) + key[0])
        obj.location = key[1:4]
        obj.rotation_quaternion = key[4:8]
        obj.data.lens = key[8]
        scene.render.filepath = image
        bpy.ops.render.render(write_still=True)


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    chunk, engine, samples = args[0], args[1], int(args[2])
    width, height = int(args[3]), int(args[4])
    scene = bpy.context.scene
    render = scene.render
    render.engine = ENGINES[engine]
    if engine == "cycles":
        scene.cycles.samples = samples
        scene.cycles.device = 'CPU'
        scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
        for layer in scene.view_layers:
            layer.cycles.use_denoising = False
    elif engine == "eevee":
        scene.eevee.taa_render_samples = samples
    set_render_size(scene, width, height)
    render.use_file_extension = False
    render.image_settings.file_format = 'PNG'
    render.image_settings.color_mode = 'RGB'
    render.image_settings.color_depth = '8'
    obj = flypath_camera(scene)
    prepare_camera(obj)
    obj.animation_data_clear()
    obj.data.animation_data_clear()
    scene.camera = obj
    with open(chunk) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    for row in rows:
        frame, pose_file, image, subframe_images = row[0], row[1], row[2], row[3:]
        values = read_pose(pose_file)
        pose = values["POSE"]
        keys = values.get("SUBFRAMES")
        if keys and engine != "workbench":
            set_motion_blur(scene, engine, obj, values["SHUTTER"], len(keys))
            key_camera(obj, int(frame), keys)
        scene.frame_set(int(frame))
        if not keys or engine == "workbench":
            obj.location = pose[0:3]
            obj.rotation_quaternion = pose[3:7]
            obj.data.lens = pose[7]
        if len(pose) > 8:  # a lens: focus distance, aperture_fstop, least samples
            set_depth_of_field(scene, obj.data, pose[8], pose[9])
            set_samples(scene, engine, max(samples, pose[10]))
        else:
            obj.data.dof.use_dof = False
            set_samples(scene, engine, samples)
        if keys and engine == "workbench":
            render_subframes(scene, obj, frame, keys, subframe_images)
        else:
            render.filepath = image
            bpy.ops.render.render(write_still=True)
        print("flypath: frame %s rendered" % frame, flush=True)


main()
