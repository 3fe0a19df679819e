// Camera motion in a path file: the top-level `follow:` and `shake:` maps, and the keys'
// `roll`, `shake` (a fade factor) and a follow key's own `up`.
#include <cmath>

#include "path/follow.h"
#include "path/path_parser.h"

namespace flypath {
namespace {

const std::vector<std::string> kFollowFields{"look_ahead", "bank", "max_bank"};
const std::vector<std::string> kShakeFields{"rotation", "position", "frequency", "seed"};
/// The forms whose rotation already fixes the roll.
const std::vector<std::string> kRotationForms{"quaternion", "euler", "axis_angle"};

std::string rangeText(double low, bool lowIncluded, double high, bool highIncluded) {
    if (std::isinf(high))
        return std::string(lowIncluded ? "at least " : "more than ") + shortNumber(low);
    return "between " + shortNumber(low) + " and " + shortNumber(high) +
           (lowIncluded && highIncluded     ? " (both included)"
            : !lowIncluded && !highIncluded ? " (both excluded)"
            : lowIncluded                   ? " (" + shortNumber(high) + " excluded)"
                                            : " (" + shortNumber(low) + " excluded)");
}

}  // namespace

std::optional<double> PathParser::readBounded(const Field& f, const std::string& what, double low,
                                              bool lowIncluded, double high, bool highIncluded) {
    const std::optional<double> v = readNumber(f.value, f.valueMark(), what, r_);
    if (!v)
        return std::nullopt;
    const bool above = lowIncluded ? *v >= low : *v > low;
    const bool below = highIncluded ? *v <= high : *v < high;
    if (above && below)
        return v;
    r_.error(f.valueMark(), what + " must be " + rangeText(low, lowIncluded, high, highIncluded) +
                                ", got " + f.value.scalar());
    return std::nullopt;
}

void PathParser::readBoundedField(const Fields& fields, const char* name, const std::string& what,
                                  double low, bool lowIncluded, double high, bool highIncluded,
                                  double& target) {
    if (const Field* g = fields.find(name)) {
        if (auto v = readBounded(*g, what, low, lowIncluded, high, highIncluded))
            target = *v;
    }
}

/// follow: {look_ahead: S, bank: F, max_bank: DEG}.
void PathParser::parseFollow(const Field& f) {
    if (!expectMap(f, "'follow'", "look_ahead: S, bank: F, max_bank: DEG", r_))
        return;
    const Fields fields(f.value, "in 'follow'", kFollowFields, r_);
    FollowSettings& s = path_.follow;
    readBoundedField(fields, "look_ahead", "'look_ahead' (seconds)", 0.0, true, PathLimits::maxTime,
                     true, s.lookAhead);
    readBoundedField(fields, "bank", "'bank'", 0.0, true, HUGE_VAL, false, s.bank);
    readBoundedField(fields, "max_bank", "'max_bank' (degrees)", 0.0, false, 90.0, false,
                     s.maxBankDegrees);
}

/// shake: {rotation: DEG, position: UNITS, frequency: HZ, seed: N}.
void PathParser::parseShake(const Field& f) {
    if (!expectMap(f, "'shake'", "rotation: DEG, position: UNITS, frequency: HZ, seed: N", r_))
        return;
    const Fields fields(f.value, "in 'shake'", kShakeFields, r_);
    ShakeSettings& s = path_.shake;
    readBoundedField(fields, "rotation", "'rotation' (RMS degrees)", 0.0, true, 180.0, true,
                     s.rotationDegrees);
    readBoundedField(fields, "position", "'position' (RMS units)", 0.0, true,
                     PathLimits::maxCoordinate, true, s.position);
    if (const Field* g = fields.find("frequency")) {
        if (auto v = readBounded(*g, "'frequency' (Hz)", 0.0, false, HUGE_VAL, false)) {
            s.frequency = *v;
            if (*v > 0.5 * path_.fps) {
                r_.warning(g->valueMark(),
                           "'frequency' " + g->value.scalar() +
                               " Hz is above half the frame rate (" + shortNumber(0.5 * path_.fps) +
                               " Hz at " + shortNumber(path_.fps) +
                               " fps): the frames sample the shake too sparsely to show it smooth");
            }
        }
    }
    if (const Field* g = fields.find("seed")) {
        if (auto v = readBounded(*g, "'seed'", 0.0, true, 9007199254740992.0, true)) {
            if (std::floor(*v) != *v) {
                r_.error(g->valueMark(), "'seed' must be a whole number, got " + g->value.scalar());
            } else {
                s.seed = static_cast<std::uint64_t>(*v);
            }
        }
    }
}

void PathParser::parseMotionKeyFields(const Fields& fields, const Field* up, Keyframe& key) {
    const bool follow = path_.orientation == OrientationMode::Follow;
    if (up && follow) {
        if (auto v = readCoordinates(*up, "'up'")) {
            if (glm::length(*v) > PathLimits::minVectorLength)
                key.up = *v;
            else
                r_.error(up->valueMark(), "'up' has zero length; give a direction");
        }
    }
    if (const Field* g = fields.find("roll")) {
        const Field* rotation = nullptr;
        for (const std::string& form : kRotationForms) {
            if (!rotation)
                rotation = fields.find(form);
        }
        if (rotation && !follow) {
            r_.error(g->keyMark(),
                     "'roll' is for look_at keys and orientation: follow; this key "
                     "is oriented by " +
                         quote(rotation->name) +
                         ", whose rotation already fixes its roll (turn it there)");
        } else if (auto v = readBounded(*g, "'roll' (degrees)", -1e6, true, 1e6, true)) {
            key.roll = *v;
            // A look_at key's own orientation carries its roll, for the modes that
            // interpolate key orientations.
            if (key.lookAt)
                key.orientation = applyRoll(key.orientation, key.roll);
        }
    }
    readBoundedField(fields, "shake", "'shake' (a fade factor)", 0.0, true, 1.0, true, key.shake);
}

}  // namespace flypath
