#include "path/path_parser.h"

// `closed: true | false | append` and `closing_time`: a looping path, either written with
// its last key repeating the first, or closed by a key the loader appends.

#include <algorithm>
#include <cmath>

#include "path/path_checks.h"
#include "path/sampling.h"

namespace flypath {
namespace {

/// How far the first and last keys of a `closed: true` path may differ: 1e-6 of the
/// largest key distance from the origin (at least 1e-6 units), 1e-6 degrees.
constexpr double kClosedTolerance = 1e-6;
constexpr double kClosedToleranceDegrees = 1e-6;

}  // namespace

void PathParser::parseClosed(const Field* closed, const Field* closingTime) {
    bool append = false;
    if (closed) {
        const std::optional<std::string> text = readText(*closed, "'closed'", r_);
        if (!text)
            return;
        if (*text == "append") {
            append = true;
        } else if (*text != "true" && *text != "false") {
            r_.error(closed->valueMark(),
                     "'closed' must be true, false or append, got " + quote(*text));
            return;
        }
        path_.closed = *text != "false";
    }
    std::optional<double> closing;
    if (closingTime) {
        closing = readNumber(closingTime->value, closingTime->valueMark(), "'closing_time'", r_);
        if (!append) {
            r_.error(closingTime->keyMark(),
                     "'closing_time' is the duration of the segment 'closed: append' adds; "
                     "this path has no 'closed: append'");
            return;
        }
        if (closing && !(*closing > 0.0)) {
            r_.error(closingTime->valueMark(),
                     "'closing_time' must be positive, got " + closingTime->value.scalar());
            return;
        }
        // The same bounds as any other key interval (PathLimits).
        if (closing && *closing < PathLimits::minKeySpacing) {
            r_.error(closingTime->valueMark(), "'closing_time' " + closingTime->value.scalar() +
                                                   " is too short: keys must be at least " +
                                                   shortNumber(PathLimits::minKeySpacing) +
                                                   " s apart");
            return;
        }
    }
    if (!path_.closed || r_.hasErrors() || path_.keys.size() < 2)
        return;
    if (append)
        appendClosingKey(*closed, closingTime, closing);
    else
        checkLastKeyRepeatsFirst(*closed);
}

/// `closed: append`: a copy of the first key after the last, `closing` seconds later (by
/// default the mean key interval).
void PathParser::appendClosingKey(const Field& closed, const Field* closingTime,
                                  const std::optional<double>& closing) {
    const Keyframe& first = path_.keys.front();
    const double span = path_.keys.back().time - first.time;
    Keyframe closing_key = first;
    closing_key.time = path_.keys.back().time +
                       (closing ? *closing : span / static_cast<double>(path_.keys.size() - 1));
    closing_key.where = r_.at(closed.keyMark());
    const YAML::Mark blame = closingTime ? closingTime->valueMark() : closed.valueMark();
    if (!(std::abs(closing_key.time) <= PathLimits::maxTime)) {
        r_.error(blame, "the key 'closed: append' adds would be at " +
                            shortNumber(closing_key.time) +
                            " s, beyond the largest time a path may use (+-" +
                            shortNumber(PathLimits::maxTime) + " s)");
        return;
    }
    const double frames = frameCountFor(closing_key.time - first.time, path_.fps);
    if (frames > PathLimits::maxFrames) {
        r_.error(blame, "the segment 'closed: append' adds makes the path " + wholeNumber(frames) +
                            " frames long at " + shortNumber(path_.fps) +
                            " fps; a path has at most " + std::to_string(PathLimits::maxFrames) +
                            " frames");
        return;
    }
    path_.keys.push_back(closing_key);
    keyHasForm_.push_back(true);
}

/// `closed: true`: the last key must be the first key's pose (position, orientation, fov and
/// look_at target, within kClosedTolerance).
void PathParser::checkLastKeyRepeatsFirst(const Field& closed) {
    const Keyframe& first = path_.keys.front();
    const Keyframe& last = path_.keys.back();
    std::string differences;
    const auto add = [&](const std::string& what) {
        differences += (differences.empty() ? "" : ", ") + what;
    };
    double scale = 1.0;
    for (const Keyframe& k : path_.keys)
        scale = std::max(scale, glm::length(k.position));
    const double moved = glm::length(last.position - first.position);
    if (moved > kClosedTolerance * scale)
        add("position by " + shortNumber(moved));
    const double turned = degrees(angleBetween(first.orientation, last.orientation));
    if (turned > kClosedToleranceDegrees)
        add("orientation by " + shortNumber(turned) + " degrees");
    if (std::fabs(last.fov - first.fov) > kClosedToleranceDegrees)
        add("fov (" + shortNumber(first.fov) + " and " + shortNumber(last.fov) + ")");
    if (first.lookAt && last.lookAt &&
        glm::length(*first.lookAt - *last.lookAt) > kClosedTolerance * scale) {
        add("look_at target by " + shortNumber(glm::length(*first.lookAt - *last.lookAt)));
    }
    if (!differences.empty()) {
        r_.error(closed.valueMark(),
                 "closed: true needs the last key to repeat the first; " +
                     describeKey(path_, path_.keys.size() - 1) + " differs from " +
                     describeKey(path_, 0) + " in " + differences +
                     ". Repeat the first key at the end, or write 'closed: append' to have "
                     "flypath add the closing segment");
    }
}

}  // namespace flypath
