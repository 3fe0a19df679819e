# Shared by the Python scripts the tests run inside Blender: a camera's world pose per
# frame, read back with scene.frame_set(f) and converted to POV-Ray's frame from the
# definitions alone (points swap y and z; the camera's right, up and forward are its
# local +X, +Y and -Z), with Blender's own horizontal field of view at the scene's size.
# Columns: frame,px,py,pz,rx,ry,rz,ux,uy,uz,fx,fy,fz,fov (r, u, f: right, up, forward).
import math


def pov(v):
    return (v[0], v[2], v[1])


def horizontal_fov(camera, width, height):
    """The horizontal angle Blender renders with at width x height."""
    aspect = width / height
    fit = camera.sensor_fit
    if fit == 'AUTO':
        fit = 'HORIZONTAL' if aspect >= 1 else 'VERTICAL'
    if fit == 'HORIZONTAL':
        return math.degrees(camera.angle_x)
    return math.degrees(2 * math.atan(math.tan(camera.angle_y / 2) * aspect))


def write_poses(scene, obj, file, first, last, width, height):
    rows = ["frame,px,py,pz,rx,ry,rz,ux,uy,uz,fx,fy,fz,fov"]
    for frame in range(first, last + 1):
        scene.frame_set(frame)
        m = obj.matrix_world
        values = [*pov(m.translation), *pov(m.col[0].xyz), *pov(m.col[1].xyz),
                  *pov(-m.col[2].xyz), horizontal_fov(obj.data, width, height)]
        rows.append(str(frame) + "," + ",".join(repr(float(v)) for v in values))
    with open(file, "w") as f:
        f.write("\n".join(rows) + "\n")
    print("camera_csv: %s frames %d-%d into %s" % (obj.name, first, last, file))
