#include "blender/camera_import.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "blender/camera_frames.h"
#include "core/error.h"
#include "core/exact_number.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "rotation/euler.h"

namespace flypath::blender {
namespace {

// Runs inside Blender. Writes one record per line; numbers as Python's repr (exact).
const char* kReaderScript =
    R"PY(# flypath import: reads one animated camera (flypath's src/blender/camera_import.cpp).
import math
import os
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
dump_file, blend_file = args[0], args[1]
wanted = args[2] if len(args) > 2 else ""
lines = []


def finish():
    with open(dump_file, "w") as f:
        f.write("\n".join(lines) + "\n")
    sys.exit(0)


def fail(message):
    lines.append("error " + message)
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
        lines.append("note %s[%d] is animated, which a path cannot carry" % (c.data_path, c.array_index))
if camera.shift_x != 0 or camera.shift_y != 0:
    lines.append("note the lens shift (%g, %g) cannot be carried" % (camera.shift_x, camera.shift_y))

world_only = (obj.parent is not None or len(obj.constraints) > 0 or
              (obj.animation_data is not None and len(obj.animation_data.drivers) > 0) or
              tuple(obj.delta_location) != (0, 0, 0) or tuple(obj.delta_scale) != (1, 1, 1) or
              tuple(obj.delta_rotation_euler) != (0, 0, 0) or
              tuple(obj.delta_rotation_quaternion) != (1, 0, 0, 0))
lines.append("camera %s %s" % (mode, "world" if world_only else "channels"))
lines.append("name " + obj.name)


def kinds(group):
    found = sorted({p.interpolation for c in group for p in c.keyframe_points})
    return ",".join(found) if found else "-"


lines.append("interpolation %s %s %s" % (kinds(location_curves), kinds(rotation_curves),
                                        kinds(lens_curves)))

frames = sorted({p.co.x for c in location_curves + rotation_curves + lens_curves
                 for p in c.keyframe_points})
if len(frames) < 2:
    frames = [float(scene.frame_start), float(scene.frame_end)]
if frames[-1] <= frames[0]:
    fail("camera '%s' has no animation and the scene's frame range is one frame" % obj.name)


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
    lines.append("key " + " ".join(num(v) for v in [f, *location, *rotation, horizontal_fov()]))

for f in range(math.ceil(frames[0]), math.floor(frames[-1]) + 1):
    scene.frame_set(f)
    m = obj.matrix_world.normalized()
    values = [*m.translation] + [m[r][c] for c in range(3) for r in range(3)]
    lines.append("frame %d " % f + " ".join(num(v) for v in values + [horizontal_fov()]))
finish()
)PY";

std::string number(double value) {
    if (value == 0.0)
        value = 0.0;
    return exactNumber(value, "an imported path");
}

std::string vec(const Vec3& v) {
    return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
}

bool onlyLinear(const std::string& kinds) {
    return kinds == "LINEAR" || kinds == "-";
}

std::string describe(const ImportDeviation& d) {
    std::ostringstream s;
    s.precision(3);
    s << "position " << d.position << " (" << (d.pathSize > 0 ? d.position / d.pathSize : 0.0)
      << " of the path's size), rotation " << d.angle << " degrees, fov " << d.fov
      << " degrees over " << d.frames << " frames";
    return s.str();
}

}  // namespace

std::string cameraReaderScript() {
    return kReaderScript;
}

CameraDump parseCameraDump(const std::string& text) {
    CameraDump dump;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string record;
        in >> record;
        if (record.empty())
            continue;
        if (record == "error") {
            dump.error = line.substr(6);
            return dump;
        }
        if (record == "note") {
            dump.notes.push_back(line.substr(5));
        } else if (record == "name") {
            dump.camera = line.substr(5);
        } else if (record == "scene") {
            in >> dump.fps >> dump.width >> dump.height;
        } else if (record == "camera") {
            std::string how;
            in >> dump.rotationMode >> how;
            dump.worldOnly = how == "world";
        } else if (record == "interpolation") {
            in >> dump.locationKeys >> dump.rotationKeys >> dump.lensKeys;
        } else if (record == "key") {
            CameraDump::Key k;
            in >> k.frame >> k.location.x >> k.location.y >> k.location.z >> k.rotation[0] >>
                k.rotation[1] >> k.rotation[2] >> k.rotation[3] >> k.fov;
            dump.keys.push_back(k);
        } else if (record == "frame") {
            CameraDump::Frame f;
            in >> f.frame >> f.location.x >> f.location.y >> f.location.z;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    in >> f.rotation[c][r];
            in >> f.fov;
            dump.frames.push_back(f);
        } else {
            throw Error(ExitCode::InternalError,
                        "unknown record in Blender's camera dump: " + line);
        }
        if (in.fail())
            throw Error(ExitCode::InternalError,
                        "malformed line in Blender's camera dump: " + line);
    }
    return dump;
}

ImportDeviation deviationFromBlender(const CameraDump& dump, const std::vector<Pose>& poses) {
    ImportDeviation d;
    if (dump.frames.empty() || poses.empty())
        return d;
    Vec3 low(1e300), high(-1e300);
    for (const CameraDump::Frame& f : dump.frames) {
        const int i = f.frame - dump.frames.front().frame;
        if (i >= static_cast<int>(poses.size()))
            break;
        const Pose& pose = poses[i];
        const Vec3 position = fromBlenderPoint(f.location);
        low = glm::min(low, position);
        high = glm::max(high, position);
        d.position = std::max(d.position, glm::length(position - pose.position));
        // |A - B|_F = 2 sqrt(2) sin(angle / 2): accurate at small angles, unlike acos.
        const Mat3 a = fromBlenderRotation(f.rotation), b = toMatrix(pose.orientation);
        double squares = 0.0;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                squares += (a[c][r] - b[c][r]) * (a[c][r] - b[c][r]);
        d.angle =
            std::max(d.angle, degrees(2.0 * std::asin(std::min(1.0, std::sqrt(squares / 8.0)))));
        d.fov = std::max(d.fov, std::abs(f.fov - pose.fov));
        ++d.frames;
    }
    d.pathSize = glm::length(high - low);
    return d;
}

ImportedPath importedPath(const CameraDump& dump, bool everyFrame, const std::string& source) {
    ImportedPath result;
    const bool euler = dump.rotationMode == "XYZ";
    // The script sends Euler degrees for an Euler camera's own channels, else a quaternion.
    const bool eulerDegrees =
        !dump.worldOnly && dump.rotationMode != "QUATERNION" && dump.rotationMode != "AXIS_ANGLE";
    std::string orientation = "squad", position = "catmull-rom", eulerOrder;
    std::vector<std::string> cannot;
    if (everyFrame) {
        orientation = "slerp";
        position = "linear";
    } else {
        position = onlyLinear(dump.locationKeys) ? "linear" : "catmull-rom";
        if (!onlyLinear(dump.locationKeys))
            cannot.push_back("location keys are " + dump.locationKeys +
                             " (Blender's easing): written as catmull-rom");
        if (dump.worldOnly) {
            cannot.push_back(
                "the camera is parented, constrained, driven, scaled or has delta transforms: "
                "keys are its world poses at its keyframes, interpolated with squad");
        } else if (euler) {
            orientation = "euler";
            // Blender 'XYZ' is flypath intrinsic YZX [-c, -b, 90 - a] (camera_frames.h).
            eulerOrder = blenderEulerXYZOrder().name();
            if (!onlyLinear(dump.rotationKeys))
                cannot.push_back("rotation keys are " + dump.rotationKeys +
                                 " (Blender's easing): `euler` interpolates them linearly");
        } else if (dump.rotationMode == "QUATERNION") {
            // Blender interpolates the four components one by one and normalizes: nlerp.
            orientation = onlyLinear(dump.rotationKeys) ? "nlerp" : "squad";
            if (!onlyLinear(dump.rotationKeys))
                cannot.push_back("quaternion keys are " + dump.rotationKeys +
                                 ", interpolated per component by Blender: written for squad");
        } else {
            cannot.push_back("rotation mode " + dump.rotationMode +
                             " has no flypath Euler order that reproduces it: quaternion keys "
                             "interpolated with squad");
        }
        if (dump.lensKeys != "-")
            cannot.push_back("the lens is keyed (" + dump.lensKeys +
                             "): Blender interpolates the focal length, flypath the fov");
    }
    for (const std::string& note : dump.notes)
        cannot.push_back(note);

    std::string yaml = "# Imported by flypath import from " + source + ", camera '" + dump.camera +
                       "' (rotation mode " + dump.rotationMode + ").\n";
    yaml +=
        "# flypath frame 0 is the first key's frame; `flypath export --frame-offset` with\n"
        "# that frame gives Blender's numbers back.\n";
    yaml += "fps: " + number(dump.fps) + "\n";
    yaml += "size: [" + std::to_string(dump.width) + ", " + std::to_string(dump.height) + "]\n";
    yaml += "interpolation:\n  orientation: " + orientation + "\n  position: " + position + "\n";
    if (!eulerOrder.empty())
        yaml += "  euler_order: " + eulerOrder + "\n";
    yaml += "keys:\n";
    auto keyTime = [&](double frame) {
        const bool whole = frame == std::floor(frame);
        return whole ? "  - frame: " + number(frame) + "\n"
                     : "  - time: " + number(frame / dump.fps) + "   # Blender frame " +
                           number(frame) + "\n";
    };
    if (everyFrame) {
        for (const CameraDump::Frame& f : dump.frames) {
            const Quat q = quatFromMatrix(fromBlenderRotation(f.rotation));
            yaml += keyTime(f.frame);
            yaml += "    position: " + vec(fromBlenderPoint(f.location)) + "\n";
            yaml += "    quaternion: [" + number(q.w) + ", " + number(q.x) + ", " + number(q.y) +
                    ", " + number(q.z) + "]\n";
            yaml += "    fov: " + number(f.fov) + "\n";
            ++result.keys;
        }
    } else {
        for (const CameraDump::Key& k : dump.keys) {
            yaml += keyTime(k.frame);
            yaml += "    position: " + vec(fromBlenderPoint(k.location)) + "\n";
            if (orientation == "euler") {
                const Vec3 abc(k.rotation[0], k.rotation[1], k.rotation[2]);
                const EulerAngles e = fromBlenderEulerXYZ(abc);
                yaml += "    euler: {order: " + eulerOrder + ", degrees: " + vec(e) + "}\n";
            } else {
                Quat q(k.rotation[0], k.rotation[1], k.rotation[2], k.rotation[3]);
                if (eulerDegrees) {
                    // Other Euler orders: the script gave degrees; Blender 'ABC' is
                    // extrinsic 'abc' (R = R_C R_B R_A).
                    std::string lower = dump.rotationMode;
                    for (char& c : lower)
                        c = static_cast<char>(c - 'A' + 'a');
                    q = quatFromEuler(*parseEulerSequence(lower),
                                      EulerAngles(k.rotation[0], k.rotation[1], k.rotation[2]));
                }
                q = fromBlenderQuat(normalize(q));
                yaml += "    quaternion: [" + number(q.w) + ", " + number(q.x) + ", " +
                        number(q.y) + ", " + number(q.z) + "]\n";
            }
            yaml += "    fov: " + number(k.fov) + "\n";
            ++result.keys;
        }
    }

    // Measure what was written: flypath's sampling of it against Blender's frames.
    const PathLoadResult loaded = parsePathText(yaml, "imported.yaml");
    if (hasErrors(loaded.diagnostics)) {
        std::ostringstream message;
        printDiagnostics(message, loaded.diagnostics);
        throw Error(ExitCode::BadInput, "the camera makes no valid path:\n" + message.str());
    }
    result.deviation =
        deviationFromBlender(dump, sampleTrack(loaded.path, loaded.path.orientation));
    const ImportDeviation& d = result.deviation;
    const bool exact =
        d.position <= 1e-5 * std::max(d.pathSize, 1e-9) && d.angle <= 1e-3 && d.fov <= 1e-3;
    // What a path cannot carry matters where it shows: on the frames. Keys on every frame
    // carry Bezier easing or a keyed lens exactly, and then nothing is said.
    if (!exact) {
        result.warnings = cannot;
        result.warnings.push_back("the path is up to " + describe(d) +
                                  " from Blender's own per-frame poses" +
                                  (everyFrame ? "" : "; --every-frame writes one key per frame"));
    }
    result.orientation = orientation;
    result.yaml = yaml;
    return result;
}

}  // namespace flypath::blender
