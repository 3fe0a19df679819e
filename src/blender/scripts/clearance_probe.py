# flypath check --clearance through Blender (flypath's src/blender/scripts/clearance_probe.py,
# docs/clearance.md): the distance from each probe point to the nearest surface of the
# scene, with Blender's own scene.ray_cast on the evaluated depsgraph at the point's frame.
#   blender -b -Y SCENE.blend --python THIS_FILE --python-exit-code 1 -- PROBES RESULTS BLEND
# PROBES (JSON, written by flypath, everything in Blender's frame): the fan of directions,
# the refinement's constants (path/clearance_fan.h) and the points. RESULTS: one JSON
# object per line and point, {"index", "distance" (null: no ray met a surface), "inside",
# "object" (the name's bytes in hex: a name is any bytes, even not UTF-8)}; or one {"error": TEXT} line.
import ctypes
import json
import math
import os
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
probes_file, results_file, blend_file = args[0], args[1], args[2]


def write(lines):
    with open(results_file, "w", encoding="ascii") as f:
        f.write("".join(json.dumps(line, allow_nan=False) + "\n" for line in lines))


if not bpy.data.filepath or os.path.realpath(bpy.data.filepath) != os.path.realpath(blend_file):
    write([{"error": "Blender could not open it as a .blend file"}])
    sys.exit(0)

with open(probes_file, encoding="utf-8") as f:
    probes = json.load(f)
FAN = [Vector(d) for d in probes["directions"]]
REFINE = probes["refine"]
UP, RIGHT = Vector(REFINE["up"]), Vector(REFINE["right"])
scene = bpy.context.scene


def name_bytes(obj):
    """The object's name, its bytes in hex: exactly as the .blend holds it."""
    if obj is None:
        return ""
    try:
        return obj.name.encode("utf-8").hex()
    except UnicodeDecodeError:
        # A name that is not UTF-8 (an old or foreign .blend) cannot reach Python as text:
        # read ID.name itself, 66 bytes ("OB" and the name, NUL-terminated) after the five
        # pointers that open struct ID in Blender 3.4 (DNA_ID.h). Anything else there: the
        # name is unknown ("") rather than wrong.
        raw = ctypes.string_at(obj.original.as_pointer() + 5 * ctypes.sizeof(ctypes.c_void_p), 66)
        return raw[2:].split(b"\0", 1)[0].hex() if raw[:2] == b"OB" else ""


class Nearest:
    def __init__(self):
        self.found = False
        self.distance = 0.0
        self.direction = None
        self.object = None


def cast(depsgraph, origin, direction):
    hit, location, normal, _index, obj, _matrix = scene.ray_cast(depsgraph, origin, direction)
    if not hit:
        return None
    return (location - origin).length, normal, obj


def refine(depsgraph, origin, best):
    """path/clearance_fan.h's pattern search around the nearest ray of the fan. The change
    of frame mirrors (determinant -1), so a cross product here is minus the image of
    POV-Ray's: U below is -U of POV-Ray's probe, and the tries run in its order U, -U, V, -V."""
    step = REFINE["first_step_radians"]
    rounds = 0
    while step > REFINE["least_step_radians"] and rounds < REFINE["rounds"]:
        rounds += 1
        d = best.direction
        side = UP if abs(d.dot(UP)) < REFINE["up_limit"] else RIGHT
        u = d.cross(side).normalized()
        v = d.cross(u)
        closer = False
        for around in (-u, u, v, -v):
            trial = (best.direction + math.tan(step) * around).normalized()
            result = cast(depsgraph, origin, trial)
            if result is not None and result[0] < best.distance:
                best.distance, _normal, best.object = result
                best.direction = trial
                closer = True
        if not closer:
            step /= 2


def closed_around(depsgraph, obj, origin):
    """Whether `obj` alone is closed around `origin`: every ray of the fan cast at it (in
    its own space, on its evaluated mesh) meets it from behind, its normal along the ray."""
    inverse = obj.matrix_world.inverted()
    local_origin = inverse @ origin
    turn = inverse.to_3x3()
    for direction in FAN:
        local = turn @ direction
        try:
            hit, _location, normal, _index = obj.ray_cast(local_origin, local,
                                                          depsgraph=depsgraph)
        except RuntimeError:  # no mesh to cast at
            return False
        if not hit or normal.dot(local) <= 0.0:
            return False
    return True


def probe(point):
    scene.frame_set(point["frame"], subframe=point["subframe"])
    depsgraph = bpy.context.evaluated_depsgraph_get()
    origin = Vector(point["position"])
    best = Nearest()
    behind = {}  # objects some ray of the fan met first from behind
    for direction in FAN:
        result = cast(depsgraph, origin, direction)
        if result is None:
            continue
        distance, normal, obj = result
        if normal.dot(direction) > 0.0:
            behind.setdefault(obj.as_pointer(), obj)
        if not best.found or distance < best.distance:
            best.found, best.distance, best.direction, best.object = True, distance, direction, obj
    if best.found:
        refine(depsgraph, origin, best)
    # Inside: an object met from behind is closed around the point. Asked of each object
    # alone, so that solids overlapping it (a wall standing in the ground) do not hide it.
    inside = any(closed_around(depsgraph, obj, origin) for obj in behind.values())
    return {"index": point["index"], "distance": best.distance if best.found else None,
            "inside": inside, "object": name_bytes(best.object)}


write([probe(point) for point in probes["points"]])
