#include "path/camera_path.h"

#include <algorithm>

namespace flypath {

std::string_view toString(PositionMode mode) {
    switch (mode) {
        case PositionMode::CatmullRom:
            return "catmull-rom";
        case PositionMode::Centripetal:
            return "centripetal";
        case PositionMode::Linear:
            return "linear";
        case PositionMode::Tcb:
            return "tcb";
    }
    return "catmull-rom";
}

std::string_view toString(SpeedMode mode) {
    return mode == SpeedMode::Constant ? "constant" : "keyed";
}

std::string_view toString(OrientationForm form) {
    switch (form) {
        case OrientationForm::LookAt:
            return "look_at";
        case OrientationForm::Quaternion:
            return "quaternion";
        case OrientationForm::Euler:
            return "euler";
        case OrientationForm::AxisAngle:
            return "axis_angle";
    }
    return "quaternion";
}

const std::vector<PositionMode>& allPositionModes() {
    static const std::vector<PositionMode> modes{PositionMode::CatmullRom,
                                                 PositionMode::Centripetal, PositionMode::Linear,
                                                 PositionMode::Tcb};
    return modes;
}

const std::vector<SpeedMode>& allSpeedModes() {
    static const std::vector<SpeedMode> modes{SpeedMode::Keyed, SpeedMode::Constant};
    return modes;
}

bool parsePositionMode(std::string_view name, PositionMode& mode) {
    for (PositionMode m : allPositionModes()) {
        if (toString(m) == name) {
            mode = m;
            return true;
        }
    }
    return false;
}

bool parseSpeedMode(std::string_view name, SpeedMode& mode) {
    for (SpeedMode m : allSpeedModes()) {
        if (toString(m) == name) {
            mode = m;
            return true;
        }
    }
    return false;
}

TrackEnds trackEnds(const CameraPath& path) {
    return path.closed && path.keys.size() >= 3 ? TrackEnds::Closed : TrackEnds::Open;
}

std::vector<TcbParameters> tcbParameters(const CameraPath& path) {
    std::vector<TcbParameters> parameters;
    parameters.reserve(path.keys.size());
    for (const Keyframe& k : path.keys)
        parameters.push_back(k.tcb);
    return parameters;
}

bool allKeysHaveLookAt(const CameraPath& path) {
    return std::all_of(path.keys.begin(), path.keys.end(),
                       [](const Keyframe& k) { return k.lookAt.has_value(); });
}

std::vector<EulerAngles> eulerKeyAngles(const CameraPath& path) {
    std::vector<EulerAngles> angles;
    angles.reserve(path.keys.size());
    for (const Keyframe& key : path.keys) {
        if (key.form == OrientationForm::Euler && key.eulerOrder == path.eulerOrder) {
            angles.push_back(key.eulerDegrees);
        } else if (angles.empty()) {
            angles.push_back(eulerFromQuat(path.eulerOrder, key.orientation));
        } else {
            angles.push_back(eulerFromQuat(path.eulerOrder, key.orientation, angles.back()));
        }
    }
    return angles;
}

std::string describeKey(const CameraPath& path, std::size_t index) {
    std::string text = "key " + std::to_string(index);
    if (index < path.keys.size() && path.keys[index].where.line > 0) {
        text += " (line " + std::to_string(path.keys[index].where.line) + ")";
    }
    return text;
}

}  // namespace flypath
