# Builds a Blender version of scenes/gallery.pov, for rendering flypath paths with
# Blender (README, "Blender"): the same room, walls, letters, beams, north opening,
# axis markers and plinth at the same places, with the panels' patterns simplified
# to stripes of their two colours and the outdoors reduced to grass, the road, trees,
# hills and the lighthouse. Rendered with Workbench: studio light, material colours,
# the Standard view transform (so the axis markers keep their hues), no dither.
#   blender -b --factory-startup --python scenes/gallery_blend.py -- OUT.blend
# Everything below is written in POV-Ray's frame, as gallery.pov is, and changes
# frame in one place, blender_point: (x, y, z) in POV-Ray's frame is (x, z, y) in
# Blender's.
import math
import os
import sys

import bmesh
import bpy
from mathutils import Matrix, Vector

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(args) != 1:
    raise SystemExit("usage: blender -b --factory-startup --python gallery_blend.py -- OUT.blend")
out_file = args[0]

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
materials = {}


def blender_point(p):
    return Vector((p[0], p[2], p[1]))


def material(colour):
    key = tuple(round(c, 4) for c in colour)
    if key not in materials:
        m = bpy.data.materials.new("pov_%.2f_%.2f_%.2f" % key)
        m.diffuse_color = (*key, 1.0)
        materials[key] = m
    return materials[key]


def add_mesh(name, vertices, faces, colours, face_colours=None):
    """A mesh object from POV-Ray-frame vertices; face k gets colours[face_colours[k]]."""
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([blender_point(v) for v in vertices], [], faces)
    for colour in colours:
        mesh.materials.append(material(colour))
    if face_colours:
        for polygon, index in zip(mesh.polygons, face_colours):
            polygon.material_index = index
    # The frame change mirrors, so recompute outward normals rather than trust the winding.
    b = bmesh.new()
    b.from_mesh(mesh)
    bmesh.ops.recalc_face_normals(b, faces=b.faces)
    b.to_mesh(mesh)
    b.free()
    obj = bpy.data.objects.new(name, mesh)
    scene.collection.objects.link(obj)
    return obj


def box(name, low, high, colour, place=lambda p: p):
    """POV-Ray's box { low, high } with its corners moved by `place` (a wall's frame)."""
    corners = [place((x, y, z)) for x in (low[0], high[0]) for y in (low[1], high[1])
               for z in (low[2], high[2])]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return add_mesh(name, corners, faces, [colour])


def cone(name, base, apex, base_radius, apex_radius, colour, vertices=48):
    """POV-Ray's cone { base, r0, apex, r1 } (a cylinder when the radii are equal)."""
    a, b = blender_point(base), blender_point(apex)
    axis = b - a
    bpy.ops.mesh.primitive_cone_add(vertices=vertices, radius1=base_radius,
                                    radius2=apex_radius, depth=axis.length,
                                    location=(a + b) / 2)
    obj = bpy.context.active_object
    obj.name = name
    obj.rotation_mode = 'QUATERNION'
    obj.rotation_quaternion = Vector((0, 0, 1)).rotation_difference(axis)
    obj.data.materials.append(material(colour))
    return obj


def ellipsoid(name, centre, radii, colour):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=1.0,
                                         location=blender_point(centre))
    obj = bpy.context.active_object
    obj.name = name
    obj.scale = blender_point(radii)
    obj.data.materials.append(material(colour))
    return obj


def letter(name, text, size, place, facing, colour):
    """gallery.pov's Letter(): centred on `place` (on a wall), base at its height, 0.05 m
    deep in front of it, readable by a viewer looking against `facing` (the wall's
    inward normal)."""
    curve = bpy.data.curves.new(name, 'FONT')
    curve.body = text
    curve.size = size
    curve.extrude = 0.025
    curve.align_x = 'CENTER'
    curve.align_y = 'BOTTOM'
    obj = bpy.data.objects.new(name, curve)
    scene.collection.objects.link(obj)
    normal = blender_point(facing).normalized()
    up = Vector((0, 0, 1))
    obj.matrix_world = Matrix.Translation(blender_point(place) + normal * 0.025) @ Matrix(
        (up.cross(normal), up, normal)).transposed().to_4x4()
    curve.materials.append(material(colour))
    return obj


# ---------------------------------------------------------------- outdoors
sky = bpy.data.worlds.new("sky")
sky.color = (0.55, 0.72, 0.95)
scene.world = sky
box("ground", (-600, -0.12, -600), (600, -0.02, 900), (0.26, 0.48, 0.15))
box("road", (-1.5, -0.019, 10.3), (1.5, -0.01, 400), (0.62, 0.58, 0.50))
for i, (x, z, s) in enumerate([(-260, 520, 180), (200, 620, 240), (40, 420, 120),
                               (-520, 180, 200), (560, 240, 200)]):
    ellipsoid("hill_%d" % i, (x, -5, z), (s, 0.22 * s, s), (0.30, 0.42, 0.30))
for i in range(6):
    for side, (x, z0, s) in enumerate([(-4, 18, 1.0 + 0.1 * (i % 3)), (4, 22, 1.1 - 0.1 * (i % 2))]):
        z = z0 + i * 9
        cone("trunk_%d_%d" % (i, side), (x, 0, z), (x, 1.2 * s, z), 0.15 * s, 0.15 * s,
             (0.35, 0.22, 0.10), 16)
        cone("tree_%d_%d" % (i, side), (x, 0.8 * s, z), (x, 4.2 * s, z), 1.1 * s, 0.0,
             (0.10, 0.33, 0.10), 24)
lighthouse = (24, 0, 70)
for k, (y0, y1, colour) in enumerate([(0, 2, (0.85, 0.10, 0.08)), (2, 4, (1, 1, 1)),
                                      (4, 6, (0.85, 0.10, 0.08)), (6, 8, (1, 1, 1)),
                                      (8, 10, (0.85, 0.10, 0.08)), (10, 12, (1, 1, 1)),
                                      (12, 14, (0.85, 0.10, 0.08)), (14, 16, (1, 1, 1))]):
    cone("lighthouse_%d" % k, (24, y0, 70), (24, y1, 70), 2.0 - 0.05 * y0, 2.0 - 0.05 * y1, colour)
cone("lantern", (24, 16, 70), (24, 18, 70), 1.3, 1.3, (0.95, 0.85, 0.35))
cone("lighthouse_roof", (24, 18, 70), (24, 20, 70), 1.5, 0.0, (0.15, 0.15, 0.15))

# ---------------------------------------------------------------- the room
# Floor: 1 m checker tiles, light where floor(x) + floor(z) is even (POV-Ray's checker).
vertices, faces, tiles = [], [], []
for ix in range(-6, 6):
    for iz in range(-10, 10):
        n = len(vertices)
        vertices += [(ix, 0, iz), (ix + 1, 0, iz), (ix + 1, 0, iz + 1), (ix, 0, iz + 1)]
        faces.append((n, n + 1, n + 2, n + 3))
        tiles.append((ix + iz) % 2)
add_mesh("floor", vertices, faces, [(0.80, 0.80, 0.80), (0.18, 0.18, 0.18)], tiles)

wall = 0.3
box("wall_east", (6, -0.1, -10 - wall), (6 + wall, 4, 10 + wall), (0.92, 0.80, 0.76))
box("wall_west", (-6 - wall, -0.1, -10 - wall), (-6, 4, 10 + wall), (0.76, 0.84, 0.92))
box("wall_south", (-6, -0.1, -10 - wall), (6, 4, -10), (0.92, 0.90, 0.72))
stone = (0.70, 0.68, 0.64)
box("parapet", (-6, -0.1, 10), (6, 1, 10 + wall), stone)
box("lintel", (-6, 3.4, 10), (6, 4, 10 + wall), stone)
for x in (-3, 3):
    cone("column_%+d" % x, (x, 1, 10 + wall / 2), (x, 3.4, 10 + wall / 2), 0.12, 0.12, stone)
box("ceiling", (-6 - wall, 4, -10 - wall), (6 + wall, 4.2, 10 + wall), (0.80, 0.80, 0.80))
for x in (-4, -2, 0, 2, 4):
    box("beam_%+d" % x, (x - 0.12, 3.8, -10), (x + 0.12, 4, 10), (0.25, 0.18, 0.12))


# ---------------------------------------------------------------- panels and letters
def wall_frame(degrees, offset):
    """POV-Ray's `rotate y * degrees translate offset` (a wall's union in gallery.pov)."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    return lambda p: (p[0] * c + p[2] * s + offset[0], p[1] + offset[1],
                      -p[0] * s + p[2] * c + offset[2])


def panel(name, place, centre, width, height, colours):
    """gallery.pov's Panel() at `centre` (x, y) of a wall's frame, facing -z: the picture
    as horizontal stripes of its two colours, in a gold frame."""
    x, y = centre
    bands = 6
    for k in range(bands):
        y0 = y - height / 2 + k * height / bands
        box("%s_band_%d" % (name, k), (x - width / 2, y0, -0.03),
            (x + width / 2, y0 + height / bands, 0), colours[k % 2], place)
    gold = (0.78, 0.60, 0.22)
    w, h, t = width / 2, height / 2, 0.12
    box(name + "_frame_top", (x - w - t, y + h, -0.08), (x + w + t, y + h + t, 0), gold, place)
    box(name + "_frame_bottom", (x - w - t, y - h - t, -0.08), (x + w + t, y - h, 0), gold, place)
    box(name + "_frame_left", (x - w - t, y - h, -0.08), (x - w, y + h, 0), gold, place)
    box(name + "_frame_right", (x + w, y - h, -0.08), (x + w + t, y + h, 0), gold, place)


walls = [
    # name, rotation, offset, panels ((x, y), width, colours), letter, its colour
    ("east", 90, (6, 0, 0),
     [((-6, 1.7), 3, ((0.90, 0.15, 0.05), (1.00, 0.62, 0.10))),
      ((0, 1.7), 3, ((0.75, 0.05, 0.05), (1.00, 0.90, 0.80))),
      ((6, 1.7), 3, ((0.95, 0.35, 0.10), (0.35, 0.05, 0.05)))], "E", (0.70, 0.05, 0.05)),
    ("west", -90, (-6, 0, 0),
     [((-6, 1.7), 3, ((0.05, 0.20, 0.70), (0.55, 0.92, 0.98))),
      ((0, 1.7), 3, ((0.10, 0.30, 0.85), (0.85, 0.95, 1.00))),
      ((6, 1.7), 3, ((0.05, 0.10, 0.45), (0.30, 0.80, 0.90)))], "W", (0.05, 0.15, 0.60)),
    ("south", 180, (0, 0, -10),
     [((-3, 1.7), 3.4, ((1.00, 0.85, 0.10), (0.55, 0.35, 0.02))),
      ((3, 1.7), 3.4, ((0.95, 0.90, 0.60), (0.80, 0.55, 0.05)))], "S", (0.55, 0.40, 0.00)),
]
for name, degrees, offset, panels, text, colour in walls:
    place = wall_frame(degrees, offset)
    for k, (centre, width, colours) in enumerate(panels):
        panel("panel_%s_%d" % (name, k), place, centre, width, 1.8, colours)
    inward = [a - b for a, b in zip(place((0, 0, -1)), place((0, 0, 0)))]
    letter("letter_" + text, text, 0.8, place((0, 2.85, 0)), inward, colour)
letter("letter_N_inside", "N", 0.5, (0, 3.48, 10), (0, 0, -1), (0.10, 0.10, 0.10))
letter("letter_N_outside", "N", 0.5, (0, 3.48, 10 + wall), (0, 0, 1), (0.10, 0.10, 0.10))

# ---------------------------------------------------------------- axis markers
# +x red, +y green, +z blue, 1.5 m shafts with cones, grey stubs on -x and -z, a white
# ball at the origin, 0.01 m above the floor, on a low grey plinth.
lift, radius, length = 0.01, 0.05, 1.5
for axis, colour in (((1, 0, 0), (0.95, 0.05, 0.05)), ((0, 1, 0), (0.05, 0.85, 0.05)),
                     ((0, 0, 1), (0.05, 0.15, 0.95))):
    at = lambda d: (axis[0] * d, axis[1] * d + lift, axis[2] * d)
    name = "axis_" + "xyz"[axis.index(1)]
    cone(name, at(0), at(length), radius, radius, colour)
    cone(name + "_tip", at(length), at(length + 0.3), radius * 3, 0.0, colour)
cone("stub_x", (0, lift, 0), (-0.5, lift, 0), radius * 0.8, radius * 0.8, (0.5, 0.5, 0.5))
cone("stub_z", (0, lift, 0), (0, lift, -0.5), radius * 0.8, radius * 0.8, (0.5, 0.5, 0.5))
ellipsoid("origin", (0, lift, 0), (radius * 2.4,) * 3, (1, 1, 1))
cone("plinth", (0, -0.05, 0), (0, 0.005, 0), 0.6, 0.6, (0.45, 0.45, 0.45), 64)

# ---------------------------------------------------------------- camera and render
# gallery.pov's stand-alone camera; flypath renders with its own `flypath_camera`.
camera = bpy.data.objects.new("gallery_camera", bpy.data.cameras.new("gallery_camera"))
scene.collection.objects.link(camera)
camera.data.sensor_fit = 'HORIZONTAL'
camera.data.angle = math.radians(60)
eye, target = blender_point((-2.5, 1.8, -8.5)), blender_point((0, 0.9, 0))
camera.location = eye
camera.rotation_mode = 'QUATERNION'
camera.rotation_quaternion = (target - eye).to_track_quat('-Z', 'Y')
scene.camera = camera

scene.render.engine = 'BLENDER_WORKBENCH'
shading = scene.display.shading
shading.light = 'STUDIO'
shading.color_type = 'MATERIAL'
shading.show_object_outline = False
shading.show_shadows = False
shading.show_cavity = False
shading.show_specular_highlight = False
scene.render.dither_intensity = 0.0
scene.view_settings.view_transform = 'Standard'
scene.view_settings.look = 'None'
scene.render.image_settings.file_format = 'PNG'
scene.render.image_settings.color_mode = 'RGB'
scene.render.resolution_x = 320
scene.render.resolution_y = 240
scene.render.resolution_percentage = 100
os.makedirs(os.path.dirname(os.path.abspath(out_file)), exist_ok=True)
bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(out_file))
print("gallery_blend.py: %d objects into %s" % (len(scene.objects), out_file))
