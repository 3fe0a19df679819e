#include "blender/imported_path.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "blender/camera_frames.h"
#include "core/error.h"
#include "core/number_format.h"
#include "core/quoting.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "rotation/euler.h"

namespace flypath::blender {
namespace {

std::string number(double value) {
    return exactNumber(value, "an imported path", NegativeZero::AsZero);
}

std::string vec(const Vec3& v) {
    return vectorText(v, number);
}

std::string quaternion(const Quat& q) {
    return "[" + number(q.w) + ", " + number(q.x) + ", " + number(q.y) + ", " + number(q.z) + "]";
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

// How the path interpolates what the camera's keys give, and what it cannot carry.
struct ImportModes {
    std::string orientation = "squad";
    std::string position = "catmull-rom";
    std::string eulerOrder;           ///< set for `orientation: euler`
    bool eulerDegrees = false;        ///< the keys' rotations are Euler degrees (other orders)
    std::vector<std::string> cannot;  ///< what a path cannot carry
};

ImportModes importModes(const CameraDump& dump, bool everyFrame) {
    ImportModes m;
    // The script sends Euler degrees for an Euler camera's own channels, else a quaternion.
    m.eulerDegrees =
        !dump.worldOnly && dump.rotationMode != "QUATERNION" && dump.rotationMode != "AXIS_ANGLE";
    if (everyFrame) {
        m.orientation = "slerp";
        m.position = "linear";
    } else {
        m.position = onlyLinear(dump.locationKeys) ? "linear" : "catmull-rom";
        if (!onlyLinear(dump.locationKeys))
            m.cannot.push_back("location keys are " + dump.locationKeys +
                               " (Blender's easing): written as catmull-rom");
        if (dump.worldOnly) {
            m.cannot.push_back(
                "the camera is parented, constrained, driven, scaled or has delta transforms: "
                "keys are its world poses at its keyframes, interpolated with squad");
        } else if (dump.rotationMode == "XYZ") {
            m.orientation = "euler";
            // Blender 'XYZ' is flypath intrinsic YZX [-c, -b, 90 - a] (camera_frames.h).
            m.eulerOrder = blenderEulerXYZOrder().name();
            if (!onlyLinear(dump.rotationKeys))
                m.cannot.push_back("rotation keys are " + dump.rotationKeys +
                                   " (Blender's easing): `euler` interpolates them linearly");
        } else if (dump.rotationMode == "QUATERNION") {
            // Blender interpolates the four components one by one and normalizes: nlerp.
            m.orientation = onlyLinear(dump.rotationKeys) ? "nlerp" : "squad";
            if (!onlyLinear(dump.rotationKeys))
                m.cannot.push_back("quaternion keys are " + dump.rotationKeys +
                                   ", interpolated per component by Blender: written for squad");
        } else {
            m.cannot.push_back("rotation mode " + dump.rotationMode +
                               " has no flypath Euler order that reproduces it: quaternion keys "
                               "interpolated with squad");
        }
        if (dump.lensKeys != "-")
            m.cannot.push_back("the lens is keyed (" + dump.lensKeys +
                               "): Blender interpolates the focal length, flypath the fov");
    }
    for (const std::string& note : dump.notes)
        m.cannot.push_back(note);
    return m;
}

// A key's first line: its frame, or its time when it sits between Blender's frames.
std::string keyTime(double frame, double fps) {
    const bool whole = frame == std::floor(frame);
    return whole
               ? "  - frame: " + number(frame) + "\n"
               : "  - time: " + number(frame / fps) + "   # Blender frame " + number(frame) + "\n";
}

// One key at each of the camera's keyframes, in POV-Ray's frame.
std::string keyframeKeys(const CameraDump& dump, const ImportModes& m) {
    std::string yaml;
    for (const CameraDump::Key& k : dump.keys) {
        yaml += keyTime(k.frame, dump.fps);
        yaml += "    position: " + vec(fromBlenderPoint(k.location)) + "\n";
        if (m.orientation == "euler") {
            const Vec3 abc(k.rotation[0], k.rotation[1], k.rotation[2]);
            const EulerAngles e = fromBlenderEulerXYZ(abc);
            yaml += "    euler: {order: " + m.eulerOrder + ", degrees: " + vec(e) + "}\n";
        } else {
            Quat q(k.rotation[0], k.rotation[1], k.rotation[2], k.rotation[3]);
            if (m.eulerDegrees) {
                // Other Euler orders: the script gave degrees; Blender 'ABC' is
                // extrinsic 'abc' (R = R_C R_B R_A).
                std::string lower = dump.rotationMode;
                for (char& c : lower)
                    c = static_cast<char>(c - 'A' + 'a');
                q = quatFromEuler(*parseEulerSequence(lower),
                                  EulerAngles(k.rotation[0], k.rotation[1], k.rotation[2]));
            }
            yaml += "    quaternion: " + quaternion(fromBlenderQuat(normalize(q))) + "\n";
        }
        yaml += "    fov: " + number(k.fov) + "\n";
    }
    return yaml;
}

// One key on every whole frame, from the world poses.
std::string everyFrameKeys(const CameraDump& dump) {
    std::string yaml;
    for (const CameraDump::Frame& f : dump.frames) {
        yaml += keyTime(f.frame, dump.fps);
        yaml += "    position: " + vec(fromBlenderPoint(f.location)) + "\n";
        yaml +=
            "    quaternion: " + quaternion(quatFromMatrix(fromBlenderRotation(f.rotation))) + "\n";
        yaml += "    fov: " + number(f.fov) + "\n";
    }
    return yaml;
}

}  // namespace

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
    const ImportModes modes = importModes(dump, everyFrame);
    // The names are the .blend's to choose: in the comment as data (commentName), so that
    // no byte of them ends the comment and adds a field.
    const std::string camera = commentName(dump.camera) == dump.camera ? "'" + dump.camera + "'"
                                                                       : pythonString(dump.camera);
    std::string yaml = "# Imported by flypath import from " + commentName(source) + ", camera " +
                       camera + " (rotation mode " + commentName(dump.rotationMode) + ").\n";
    yaml +=
        "# flypath frame 0 is the first key's frame; `flypath export --frame-offset` with\n"
        "# that frame gives Blender's numbers back.\n";
    yaml += "fps: " + number(dump.fps) + "\n";
    yaml += "size: [" + std::to_string(dump.width) + ", " + std::to_string(dump.height) + "]\n";
    yaml += "interpolation:\n  orientation: " + modes.orientation +
            "\n  position: " + modes.position + "\n";
    if (!modes.eulerOrder.empty())
        yaml += "  euler_order: " + modes.eulerOrder + "\n";
    yaml += "keys:\n";
    yaml += everyFrame ? everyFrameKeys(dump) : keyframeKeys(dump, modes);
    result.keys = static_cast<int>(everyFrame ? dump.frames.size() : dump.keys.size());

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
        result.warnings = modes.cannot;
        result.warnings.push_back("the path is up to " + describe(d) +
                                  " from Blender's own per-frame poses" +
                                  (everyFrame ? "" : "; --every-frame writes one key per frame"));
    }
    result.orientation = modes.orientation;
    result.yaml = yaml;
    return result;
}

}  // namespace flypath::blender
