#include "rotation/orientation_mode.h"

#include <algorithm>

namespace flypath {

const EnumNames<OrientationMode>& orientationModeNames() {
    static const EnumNames<OrientationMode> names{
        {OrientationMode::Squad, "squad"},   {OrientationMode::SquadTimed, "squad-timed"},
        {OrientationMode::Spline, "spline"}, {OrientationMode::Tcb, "tcb"},
        {OrientationMode::Slerp, "slerp"},   {OrientationMode::Nlerp, "nlerp"},
        {OrientationMode::Euler, "euler"},   {OrientationMode::LookAt, "look-at"},
        {OrientationMode::Follow, "follow"}};
    return names;
}

std::string_view toString(OrientationMode mode) {
    return orientationModeNames().nameOf(mode);
}

const std::vector<OrientationMode>& allOrientationModes() {
    static const std::vector<OrientationMode> modes = [] {
        std::vector<OrientationMode> all = orientationModeNames().values();
        all.erase(std::remove(all.begin(), all.end(), OrientationMode::Follow), all.end());
        return all;
    }();
    return modes;
}

bool parseOrientationMode(std::string_view name, OrientationMode& mode) {
    const std::optional<OrientationMode> parsed = orientationModeNames().parse(name);
    if (parsed)
        mode = *parsed;
    return parsed.has_value();
}

}  // namespace flypath
