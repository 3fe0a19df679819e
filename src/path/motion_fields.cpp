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

/// follow: {look_ahead: S, bank: F, max_bank: DEG}.
void PathParser::parseFollow(const Field& f) {
    if (!expectMap(f, "'follow'", "look_ahead: S, bank: F, max_bank: DEG", r_))
        return;
    const Fields fields(f.value, "in 'follow'", kFollowFields, r_);
    constexpr double kInf = HUGE_VAL;
    FollowSettings& s = path_.follow;
    if (const Field* g = fields.find("look_ahead")) {
        if (auto v =
                readBounded(*g, "'look_ahead' (seconds)", 0.0, true, PathLimits::maxTime, true))
            s.lookAhead = *v;
    }
    if (const Field* g = fields.find("bank")) {
        if (auto v = readBounded(*g, "'bank'", 0.0, true, kInf, false))
            s.bank = *v;
    }
    if (const Field* g = fields.find("max_bank")) {
        if (auto v = readBounded(*g, "'max_bank' (degrees)", 0.0, false, 90.0, false))
            s.maxBankDegrees = *v;
    }
}

/// shake: {rotation: DEG, position: UNITS, frequency: HZ, seed: N}.
void PathParser::parseShake(const Field& f) {
    if (!expectMap(f, "'shake'", "rotation: DEG, position: UNITS, frequency: HZ, seed: N", r_))
        return;
    const Fields fields(f.value, "in 'shake'", kShakeFields, r_);
    constexpr double kInf = HUGE_VAL;
    ShakeSettings& s = path_.shake;
    if (const Field* g = fields.find("rotation")) {
        if (auto v = readBounded(*g, "'rotation' (RMS degrees)", 0.0, true, 180.0, true))
            s.rotationDegrees = *v;
    }
    if (const Field* g = fields.find("position")) {
        if (auto v = readBounded(*g, "'position' (RMS units)", 0.0, true, PathLimits::maxCoordinate,
                                 true))
            s.position = *v;
    }
    if (const Field* g = fields.find("frequency")) {
        if (auto v = readBounded(*g, "'frequency' (Hz)", 0.0, false, kInf, false)) {
            s.frequency = *v;
            if (*v > 0.5 * path_.fps) {
                r_.warning(g->valueMark(),
                           "'frequency' " + g->value.scalar() +
                               " Hz is above half the frame "
                               "rate (" +
                               shortNumber(0.5 * path_.fps) + " Hz at " + shortNumber(path_.fps) +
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
            if (glm::length(*v) > 1e-12)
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
    if (const Field* g = fields.find("shake")) {
        if (auto v = readBounded(*g, "'shake' (a fade factor)", 0.0, true, 1.0, true))
            key.shake = *v;
    }
}

}  // namespace flypath
