#include "path/camera_path.h"

#include <algorithm>

namespace flypath {

const EnumNames<PositionMode>& positionModeNames() {
    static const EnumNames<PositionMode> names{{PositionMode::CatmullRom, "catmull-rom"},
                                               {PositionMode::Centripetal, "centripetal"},
                                               {PositionMode::Linear, "linear"},
                                               {PositionMode::Tcb, "tcb"}};
    return names;
}

const EnumNames<SpeedMode>& speedModeNames() {
    static const EnumNames<SpeedMode> names{{SpeedMode::Keyed, "keyed"},
                                            {SpeedMode::Constant, "constant"}};
    return names;
}

const EnumNames<OrientationForm>& orientationFormNames() {
    static const EnumNames<OrientationForm> names{{OrientationForm::LookAt, "look_at"},
                                                  {OrientationForm::Quaternion, "quaternion"},
                                                  {OrientationForm::Euler, "euler"},
                                                  {OrientationForm::AxisAngle, "axis_angle"}};
    return names;
}

std::string_view toString(PositionMode mode) {
    return positionModeNames().nameOf(mode);
}

std::string_view toString(SpeedMode mode) {
    return speedModeNames().nameOf(mode);
}

std::string_view toString(OrientationForm form) {
    return orientationFormNames().nameOf(form);
}

const std::vector<PositionMode>& allPositionModes() {
    static const std::vector<PositionMode> modes = positionModeNames().values();
    return modes;
}

TrackEnds trackEnds(const CameraPath& path) {
    return path.closed && path.keys.size() >= 3 ? TrackEnds::Closed : TrackEnds::Open;
}

OrientationKeys orientationKeys(const CameraPath& path) {
    OrientationKeys keys;
    keys.times.reserve(path.keys.size());
    keys.rotations.reserve(path.keys.size());
    for (const Keyframe& k : path.keys) {
        keys.times.push_back(k.time);
        keys.rotations.push_back(k.orientation);
    }
    return keys;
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

}  // namespace flypath
