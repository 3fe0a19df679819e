#include "path/path_parser.h"

// The timing fields of a path file: a key's `ease`, and `interpolation`'s `accelerate` and
// `decelerate` for `speed: constant` (docs/path-files.md; what they do is easing.h and
// speed_ramps.h).

namespace flypath {
namespace {

const std::vector<std::string> kEaseFields{"in", "out"};

/// An ease value in [0, 1], or an error at the value.
std::optional<double> readEaseValue(const Field& f, const std::string& what, Reporter& r) {
    const std::optional<double> e = readNumber(f.value, f.valueMark(), what, r);
    if (!e)
        return std::nullopt;
    if (!(*e >= 0.0 && *e <= 1.0)) {
        r.error(f.valueMark(), what +
                                   " must be between 0 and 1 (0 changes nothing, 1 brings the "
                                   "camera to rest at the key), got " +
                                   f.value.scalar());
        return std::nullopt;
    }
    return e;
}

}  // namespace

void PathParser::parseEase(const Fields& fields, const std::string& name, Keyframe& key) {
    const Field* f = fields.find("ease");
    if (!f)
        return;
    if (path_.speed == SpeedMode::Constant) {
        r_.error(f->keyMark(),
                 "'ease' in " + name +
                     " has no effect under speed: constant (constant speed decides the "
                     "timing); ramp the speed with interpolation: {accelerate: S, decelerate: "
                     "S}, or use speed: keyed");
        return;
    }
    KeyEase ease;
    if (f->value.isMap()) {
        const Fields parts(f->value, "in 'ease' of " + name, kEaseFields, r_);
        const Field* in = parts.find("in");
        const Field* out = parts.find("out");
        if (!in && !out) {
            r_.error(f->valueMark(),
                     "'ease' of " + name + " needs 'in' or 'out' (or both), each between 0 and 1");
            return;
        }
        if (in) {
            const std::optional<double> e = readEaseValue(*in, "'ease' 'in'", r_);
            if (!e)
                return;
            ease.in = *e;
        }
        if (out) {
            const std::optional<double> e = readEaseValue(*out, "'ease' 'out'", r_);
            if (!e)
                return;
            ease.out = *e;
        }
    } else {
        const std::optional<double> e = readEaseValue(*f, "'ease'", r_);
        if (!e)
            return;
        ease.in = ease.out = *e;
    }
    key.ease = ease;
    if (ease.in != ease.out) {
        r_.warning(f->keyMark(),
                   name + " eases in " + shortNumber(ease.in) + " and out " +
                       shortNumber(ease.out) +
                       ": its rates differ on the two sides, so the motion is not C1 at this "
                       "key (by design); give one 'ease: E' to keep a C1 mode C1 there");
    }
}

void PathParser::parseSpeedRamps(const Fields& interpolation) {
    double* targets[] = {&path_.ramps.accelerate, &path_.ramps.decelerate};
    const char* names[] = {"accelerate", "decelerate"};
    for (std::size_t j = 0; j < 2; ++j) {
        const Field* f = interpolation.find(names[j]);
        if (!f)
            continue;
        const std::string what = quote(names[j]);
        const std::optional<double> s = readNumber(f->value, f->valueMark(), what, r_);
        if (!s)
            continue;
        if (path_.speed != SpeedMode::Constant) {
            r_.error(f->keyMark(), what +
                                       " ramps only speed: constant (with speed: keyed the key "
                                       "times decide the pace; ease keys with 'ease' instead)");
            continue;
        }
        if (!(*s >= 0.0)) {
            r_.error(f->valueMark(), what + " must be 0 or more seconds, got " + f->value.scalar());
            continue;
        }
        *targets[j] = *s;
        if (!lastRampField_ || f->keyMark().line > lastRampField_->mark.line ||
            (f->keyMark().line == lastRampField_->mark.line &&
             f->keyMark().column > lastRampField_->mark.column)) {
            lastRampField_ = FieldAt{names[j], f->valueMark()};
        }
    }
}

void PathParser::checkSpeedRampsFit() {
    if (!lastRampField_ || path_.keys.size() < 2)
        return;
    // Keys out of order are an error of their own, and leave no duration to compare.
    for (std::size_t i = 1; i < path_.keys.size(); ++i) {
        if (!(path_.keys[i].time > path_.keys[i - 1].time))
            return;
    }
    const double duration = path_.keys.back().time - path_.keys.front().time;
    const double ramps = path_.ramps.accelerate + path_.ramps.decelerate;
    if (ramps <= duration)
        return;
    r_.error(lastRampField_->mark, "'accelerate' " + shortNumber(path_.ramps.accelerate) +
                                       " s + 'decelerate' " + shortNumber(path_.ramps.decelerate) +
                                       " s = " + shortNumber(ramps) +
                                       " s is longer than the path's " + shortNumber(duration) +
                                       " s (first key to last); the ramps must fit in it");
}

}  // namespace flypath
