#include "path/path_parser.h"

// A key's orientation forms: quaternion, euler, axis_angle, look_at (with up), one
// function each.

#include <algorithm>
#include <cctype>
#include <cmath>

#include "path/suggest.h"

namespace flypath {
namespace {

const std::vector<std::string> kEulerFields{"order", "degrees"};
const std::vector<std::string> kAxisAngleFields{"axis", "degrees"};

std::vector<std::string> eulerSequenceNames() {
    std::vector<std::string> names;
    for (const EulerSequence& s : allEulerSequences())
        names.push_back(s.name());
    return names;
}

/// "[x, y, z]" as messages quote a vector back.
std::string shortVector(const Vec3& v) {
    return vectorText(v, [](double c) { return shortNumber(c); });
}

}  // namespace

std::optional<EulerSequence> readEulerSequence(const Field& f, const std::string& what,
                                               Reporter& r) {
    const std::optional<std::string> text = readText(f, what, r);
    if (!text)
        return std::nullopt;
    if (auto seq = parseEulerSequence(*text))
        return seq;
    std::string upper = *text;
    std::string lower = *text;
    for (char& c : upper)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (char& c : lower)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string message = "unknown Euler order " + quote(*text);
    if (parseEulerSequence(upper)) {
        message += "; did you mean " + quote(upper) + " (intrinsic, rotating axes) or " +
                   quote(lower) + " (extrinsic, fixed axes)?";
    } else {
        const std::string suggestion = closestMatch(*text, eulerSequenceNames());
        if (!suggestion.empty())
            message += "; did you mean " + quote(suggestion) + "?";
    }
    message += std::string(message.back() == '?' ? " " : ". ") + "Allowed: the 24 scipy names " +
               joinNames(eulerSequenceNames()) + " (upper-case intrinsic, lower-case extrinsic)";
    r.error(f.valueMark(), message);
    return std::nullopt;
}

void PathParser::parseOrientation(const Field& f, const Field* up, const std::string& name,
                                  bool positionValid, Keyframe& key) {
    const std::optional<OrientationForm> form = orientationFormNames().parse(f.name);
    if (!form)
        return;
    switch (*form) {
        case OrientationForm::Quaternion:
            parseQuaternion(f, key);
            return;
        case OrientationForm::Euler:
            parseEuler(f, key);
            return;
        case OrientationForm::AxisAngle:
            parseAxisAngle(f, key);
            return;
        case OrientationForm::LookAt:
            parseLookAt(f, up, name, positionValid, key);
            return;
    }
}

/// quaternion: [w, x, y, z], normalized on load.
void PathParser::parseQuaternion(const Field& f, Keyframe& key) {
    const auto q = readNumbers(f.value, f.valueMark(), "'quaternion'", {"w", "x", "y", "z"},
                               "[w, x, y, z]", r_);
    if (!q)
        return;
    const Quat raw((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
    const double length = std::sqrt(raw.w * raw.w + raw.x * raw.x + raw.y * raw.y + raw.z * raw.z);
    if (!(length > PathLimits::minVectorLength) || !std::isfinite(length)) {
        r_.error(f.valueMark(),
                 "'quaternion' has zero length; a rotation needs a "
                 "non-zero [w, x, y, z] (it is normalized on load)");
        return;
    }
    key.orientation = Quat(raw.w / length, raw.x / length, raw.y / length, raw.z / length);
    key.form = OrientationForm::Quaternion;
}

/// euler: {order: YXZ, degrees: [a, b, c]}, kept as written for `orientation: euler`.
void PathParser::parseEuler(const Field& f, Keyframe& key) {
    if (!expectMap(f, "'euler'", "order: YXZ, degrees: [a, b, c]", r_))
        return;
    const Fields fields(f.value, "in 'euler'", kEulerFields, r_);
    const auto required =
        requireFields(fields, "'euler'", f.keyMark(),
                      {{"order", " (for instance YXZ)"}, {"degrees", " [a, b, c]"}}, r_);
    if (!required)
        return;
    const Field& order = *(*required)[0];
    const Field& degreesField = *(*required)[1];
    const std::optional<EulerSequence> seq = readEulerSequence(order, "'order'", r_);
    const auto angles = readNumbers(degreesField.value, degreesField.valueMark(), "'degrees'",
                                    {"the first angle", "the second angle", "the third angle"},
                                    "[a, b, c] in the order's axis order", r_);
    if (!seq || !angles)
        return;
    key.eulerOrder = *seq;
    key.eulerDegrees = EulerAngles((*angles)[0], (*angles)[1], (*angles)[2]);
    key.orientation = quatFromEuler(*seq, key.eulerDegrees);
    key.form = OrientationForm::Euler;
}

/// axis_angle: {axis: [x, y, z], degrees: d}.
void PathParser::parseAxisAngle(const Field& f, Keyframe& key) {
    if (!expectMap(f, "'axis_angle'", "axis: [x, y, z], degrees: d", r_))
        return;
    const Fields fields(f.value, "in 'axis_angle'", kAxisAngleFields, r_);
    const auto required = requireFields(fields, "'axis_angle'", f.keyMark(),
                                        {{"axis", " [x, y, z]"}, {"degrees", ""}}, r_);
    if (!required)
        return;
    const Field& axisField = *(*required)[0];
    const Field& degreesField = *(*required)[1];
    const std::optional<Vec3> axis = readCoordinates(axisField, "'axis'");
    const std::optional<double> angle =
        readNumber(degreesField.value, degreesField.valueMark(), "'degrees'", r_);
    if (!axis || !angle)
        return;
    if (!(glm::length(*axis) > PathLimits::minVectorLength)) {
        r_.error(axisField.valueMark(), "'axis' has zero length; give a direction");
        return;
    }
    key.orientation = quatFromAxisAngle(*axis, radians(*angle));
    key.form = OrientationForm::AxisAngle;
}

/// look_at: [x, y, z] with an optional up (default +y): aimed from the key's position.
void PathParser::parseLookAt(const Field& f, const Field* up, const std::string& name,
                             bool positionValid, Keyframe& key) {
    const std::optional<Vec3> target = readCoordinates(f, "'look_at'");
    std::optional<Vec3> upVector = Vec3(0.0, 1.0, 0.0);
    if (up) {
        upVector = readCoordinates(*up, "'up'");
        if (upVector && !(glm::length(*upVector) > PathLimits::minVectorLength)) {
            r_.error(up->valueMark(), "'up' has zero length; give a direction");
            upVector.reset();
        }
    }
    if (!target || !upVector)
        return;
    key.lookAt = *target;
    key.up = *upVector;
    key.form = OrientationForm::LookAt;
    if (!positionValid)
        return;
    const Vec3 forward = *target - key.position;
    const double scale = std::max({1.0, glm::length(*target), glm::length(key.position)});
    if (glm::length(forward) <= 1e-9 * scale) {
        r_.error(f.valueMark(), "'look_at' " + shortVector(*target) +
                                    " is the camera position; the view direction is "
                                    "undefined. Aim at a point away from the camera");
        return;
    }
    const Vec3 sine = glm::cross(glm::normalize(forward), glm::normalize(*upVector));
    if (glm::length(sine) < 1e-6) {
        if (up) {
            r_.error(up->valueMark(), "'up' " + shortVector(*upVector) +
                                          " is parallel to the view direction " +
                                          shortVector(forward) +
                                          " (from 'position' to 'look_at'); the roll "
                                          "is undefined. Give another 'up'");
        } else {
            r_.error(f.valueMark(), name + " looks straight along the default up +y " +
                                        "(view direction " + shortVector(forward) +
                                        "); the roll is undefined. Give an 'up'");
        }
        return;
    }
    key.orientation = lookRotation(forward, *upVector);
}

}  // namespace flypath
