#include "path/path_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/input_file.h"
#include "path/path_checks.h"
#include "path/sampling.h"
#include "path/scene_name.h"
#include "path/suggest.h"
#include "path/yaml_documents.h"
#include "path/yaml_reader.h"

namespace flypath {
namespace {

const std::vector<std::string> kTopLevelFields{"fps",  "size",   "scene",       "interpolation",
                                               "keys", "closed", "closing_time"};
/// `scene:` as a map: one scene per renderer.
const std::vector<std::string> kSceneFields{"povray", "blender"};
const std::vector<std::string> kInterpolationFields{"orientation", "position", "speed",
                                                    "euler_order"};
const std::vector<std::string> kKeyFields{"time", "frame",      "position",   "look_at",
                                          "up",   "quaternion", "euler",      "axis_angle",
                                          "fov",  "tension",    "continuity", "bias"};
/// The Kochanek-Bartels key fields, used under `orientation: tcb` or `position: tcb`.
const std::vector<std::string> kTcbFields{"tension", "continuity", "bias"};
const std::vector<std::string> kOrientationFields = orientationFormNames().names();
const std::vector<std::string> kEulerFields{"order", "degrees"};
const std::vector<std::string> kAxisAngleFields{"axis", "degrees"};

std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

/// A whole number of any size: digits while they are exact, else 2.4e+10.
std::string formatCount(double n) {
    return n < 1e15 ? std::to_string(static_cast<long long>(n)) : formatNumber(n);
}

std::string formatVec(const Vec3& v) {
    return "[" + formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z) + "]";
}

std::vector<std::string> eulerSequenceNames() {
    std::vector<std::string> names;
    for (const EulerSequence& s : allEulerSequences())
        names.push_back(s.name());
    return names;
}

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

/// What parsing one key of 'keys' shares with its parts and with the next key.
struct KeyState {
    /// The last key whose time was read, named in "not after" messages.
    struct TimedKey {
        double time = 0.0;
        std::string name;     ///< "key 2"
        std::string written;  ///< as the file gave it: "time 1.5" or "frame 36 (1.5 s)"
        int line = 0;
        YAML::Mark mark;  ///< of the time (or frame) value
    };
    std::optional<TimedKey> previous;
    std::optional<double> firstTime;  ///< key 0's time, when it was read
    bool timesValid = true;           ///< every key's time was read and in order
    bool positionValid = false;       ///< this key's position was read
};

/// Turns a YAML document into a CameraPath, collecting every problem.
class PathParser {
  public:
    PathParser(Reporter& reporter, const std::filesystem::path& fileName)
        : r_(reporter), fileName_(fileName) {
        path_.file = fileName;
    }

    void parse(const YamlNode& root) {
        if (root.isNull()) {
            r_.error(YAML::Mark(), "the path file is empty; it needs 'keys' (at least 2)");
            return;
        }
        if (!root.isMap()) {
            r_.error(root.mark(), "a path file must be a map of fields (" +
                                      joinNames(kTopLevelFields) + "), got " + kindOf(root));
            return;
        }
        const Fields fields(root, "at the top level", kTopLevelFields, r_);
        if (const Field* f = fields.find("fps"))
            parseFps(*f);
        if (const Field* f = fields.find("size"))
            parseSize(*f);
        if (const Field* f = fields.find("scene"))
            parseScene(*f);
        if (const Field* f = fields.find("interpolation"))
            parseInterpolation(*f);
        if (const Field* f = fields.find("keys")) {
            parseKeys(*f);
        } else {
            r_.error(root.mark(), "the path has no 'keys' (a list of at least 2 keys)");
        }
        checkTcbFieldsHaveAMode();
        parseClosed(fields.find("closed"), fields.find("closing_time"));
        if (!eulerOrderGiven_) {
            for (const Keyframe& k : path_.keys) {
                if (k.eulerOrder) {
                    path_.eulerOrder = *k.eulerOrder;
                    break;
                }
            }
        }
    }

    CameraPath& path() { return path_; }

    /// How far the first and last keys of a `closed: true` path may differ: 1e-6 of the
    /// largest key distance from the origin (at least 1e-6 units), 1e-6 degrees.
    static constexpr double kClosedTolerance = 1e-6;
    static constexpr double kClosedToleranceDegrees = 1e-6;
    const std::vector<bool>& keyHasForm() const { return keyHasForm_; }

  private:
    void parseFps(const Field& f) {
        const std::optional<double> fps = readNumber(f.value, f.valueMark(), "'fps'", r_);
        if (!fps)
            return;
        if (*fps <= 0.0) {
            r_.error(f.valueMark(), "'fps' must be positive, got " + f.value.scalar());
            return;
        }
        path_.fps = *fps;
    }

    void parseSize(const Field& f) {
        const auto wh = readNumbers(f.value, f.valueMark(), "'size'", {"width", "height"},
                                    "[width, height] in pixels", r_);
        if (!wh)
            return;
        const char* names[] = {"width", "height"};
        int values[2] = {path_.width, path_.height};
        bool ok = true;
        for (std::size_t i = 0; i < 2; ++i) {
            const YamlNode element = f.value[i];
            const double v = (*wh)[i];
            if (v <= 0.0 || std::floor(v) != v || v > 100000.0) {
                r_.error(markOf(element, f.valueMark()),
                         std::string("the ") + names[i] +
                             " in 'size' must be a positive whole number of pixels, got " +
                             element.scalar());
                ok = false;
            } else {
                values[i] = static_cast<int>(v);
            }
        }
        if (ok && static_cast<long long>(values[0]) * values[1] > PathLimits::maxPixels) {
            r_.error(f.valueMark(),
                     "'size' " + std::to_string(values[0]) + "x" + std::to_string(values[1]) +
                         " is " + std::to_string(static_cast<long long>(values[0]) * values[1]) +
                         " pixels; POV-Ray counts pixels in a 32-bit int, so a "
                         "frame has at most " +
                         std::to_string(PathLimits::maxPixels));
            ok = false;
        }
        if (ok) {
            path_.width = values[0];
            path_.height = values[1];
        }
    }

    // `scene: FILE` (a .blend is Blender's, anything else POV-Ray's) or
    // `scene: {povray: FILE, blender: FILE}`.
    void parseScene(const Field& f) {
        if (!f.value.isMap()) {
            if (const std::optional<std::filesystem::path> scene = sceneFile(f)) {
                (scene->extension() == ".blend" ? path_.blenderScene : path_.scene) = *scene;
            }
            return;
        }
        const Fields fields(f.value, "in 'scene'", kSceneFields, r_);
        if (const Field* g = fields.find("povray")) {
            if (const std::optional<std::filesystem::path> scene = sceneFile(*g))
                path_.scene = *scene;
        }
        if (const Field* g = fields.find("blender")) {
            if (const std::optional<std::filesystem::path> scene = sceneFile(*g))
                path_.blenderScene = *scene;
        }
    }

    std::optional<std::filesystem::path> sceneFile(const Field& f) {
        const std::optional<std::string> text = readText(f, "'scene'", r_);
        if (!text)
            return std::nullopt;
        if (text->empty()) {
            r_.error(f.valueMark(),
                     "'scene' is empty; name a .pov or .blend file or leave 'scene' out");
            return std::nullopt;
        }
        std::filesystem::path base = fileName_.parent_path();
        std::error_code ec;
        if (base.empty() || base.is_relative()) {
            base = std::filesystem::absolute(base.empty() ? "." : base, ec);
        }
        const std::filesystem::path scene = (base / *text).lexically_normal();
        const auto status = std::filesystem::status(scene, ec);
        if (!std::filesystem::exists(status)) {
            // Only rendering needs the scene: `sample` and `check` go on, and
            // the render runner refuses to start without it.
            r_.warning(f.valueMark(), "scene file " + quote(*text) +
                                          " does not exist (looked for " + scene.string() +
                                          "; a relative scene is relative to the path file); "
                                          "sample and check do not need it, rendering does");
        } else if (std::filesystem::is_directory(status)) {
            r_.error(f.valueMark(), "scene " + quote(*text) + " is a directory (" + scene.string() +
                                        "), not a .pov file");
        } else if (const std::string problem = sceneFileNameProblem(scene.filename().string());
                   !problem.empty()) {
            r_.error(f.valueMark(), "scene file " + quote(withVisibleControls(*text)) +
                                        " cannot be included by POV-Ray: " + problem);
        }
        return scene;
    }

    void parseInterpolation(const Field& f) {
        if (!expectMap(f, "'interpolation'", "orientation, position, speed, euler_order", r_)) {
            return;
        }
        const Fields fields(f.value, "in 'interpolation'", kInterpolationFields, r_);
        if (const Field* g = fields.find("orientation")) {
            if (auto mode = readEnum(*g, "orientation mode", orientationModeNames(), r_)) {
                path_.orientation = *mode;
            }
        }
        if (const Field* g = fields.find("position")) {
            if (auto mode = readEnum(*g, "position mode", positionModeNames(), r_)) {
                path_.position = *mode;
            }
        }
        if (const Field* g = fields.find("speed")) {
            if (auto mode = readEnum(*g, "speed mode", speedModeNames(), r_)) {
                path_.speed = *mode;
            }
        }
        if (const Field* g = fields.find("euler_order")) {
            if (auto seq = readEulerSequence(*g, "'euler_order'", r_)) {
                path_.eulerOrder = *seq;
                eulerOrderGiven_ = true;
            }
        }
    }

    void parseKeys(const Field& f) {
        if (!f.value.isSequence()) {
            r_.error(f.valueMark(), "'keys' must be a list of keys (each starting with '-'), got " +
                                        kindOf(f.value));
            return;
        }
        KeyState state;
        path_.keys.reserve(f.value.size());
        keyHasForm_.reserve(f.value.size());
        for (std::size_t i = 0; i < f.value.size(); ++i) {
            parseKey(f.value[i], i, f.valueMark(), state);
        }
        if (f.value.size() < 2) {
            r_.error(f.keyMark(),
                     "a path needs at least 2 keys, found " + std::to_string(f.value.size()));
        } else if (state.timesValid && state.firstTime && state.previous) {
            checkFrameCount(*state.firstTime, *state.previous);
        }
    }

    /// The frame count, computed as sampling does (in double, so that no
    /// int overflows first), against PathLimits::maxFrames.
    void checkFrameCount(double firstTime, const KeyState::TimedKey& last) {
        const double frames = frameCountFor(last.time - firstTime, path_.fps);
        if (frames <= PathLimits::maxFrames)
            return;
        r_.error(last.mark, last.name + ": " + last.written + " makes the path " +
                                formatCount(frames) + " frames long at " + formatNumber(path_.fps) +
                                " fps; a path has at most " +
                                std::to_string(PathLimits::maxFrames) +
                                " frames (lower 'fps' or shorten the path)");
    }

    /// readVec3, and every component within PathLimits::maxCoordinate (so
    /// that lengths, differences and interpolation stay finite).
    std::optional<Vec3> readCoordinates(const Field& f, const std::string& what) {
        const std::optional<Vec3> v = readVec3(f, what, r_);
        if (!v)
            return std::nullopt;
        for (int i = 0; i < 3; ++i) {
            if (std::abs((*v)[i]) > PathLimits::maxCoordinate) {
                r_.error(markOf(f.value[static_cast<std::size_t>(i)], f.valueMark()),
                         what + ": " + f.value[static_cast<std::size_t>(i)].scalar() +
                             " is beyond the largest coordinate a path may use (+-" +
                             formatNumber(PathLimits::maxCoordinate) + ")");
                return std::nullopt;
            }
        }
        return v;
    }

    void parseKey(const YamlNode& node, std::size_t index, const YAML::Mark& listMark,
                  KeyState& state) {
        const std::string name = "key " + std::to_string(index);
        const YAML::Mark mark = markOf(node, listMark);
        Keyframe key;
        key.where = r_.at(mark);
        if (!node.isMap()) {
            r_.error(mark,
                     name + " must be a map of fields (time, position, an orientation, ...), got " +
                         kindOf(node));
            path_.keys.push_back(key);
            keyHasForm_.push_back(false);
            return;
        }
        const Fields fields(node, "in " + name, kKeyFields, r_);
        parseKeyTime(fields, name, mark, key, state);

        if (const Field* f = fields.find("position")) {
            if (auto p = readCoordinates(*f, "'position'")) {
                key.position = *p;
                state.positionValid = true;
            } else {
                state.positionValid = false;
            }
        } else {
            r_.error(mark, name + " has no 'position' [x, y, z]");
            state.positionValid = false;
        }

        if (const Field* f = fields.find("fov")) {
            if (auto fov = readNumber(f->value, f->valueMark(), "'fov'", r_)) {
                if (*fov <= 0.0 || *fov >= 180.0) {
                    r_.error(f->valueMark(),
                             "'fov' must be between 0 and 180 degrees (both excluded), got " +
                                 f->value.scalar());
                } else {
                    key.fov = *fov;
                }
            }
        }

        parseTcbFields(fields, key);

        std::vector<const Field*> forms;
        for (const Field& g : fields.all()) {
            if (std::find(kOrientationFields.begin(), kOrientationFields.end(), g.name) !=
                kOrientationFields.end()) {
                forms.push_back(&g);
            }
        }
        // A misspelt orientation ('lookat') is reported as the unknown field it
        // is (later in the file); saying first that the key has none would
        // put the effect before its cause.
        const std::vector<std::string>& meant = fields.suggestedForUnknown();
        const bool misspeltForm = std::any_of(meant.begin(), meant.end(), [](const std::string& m) {
            return std::find(kOrientationFields.begin(), kOrientationFields.end(), m) !=
                   kOrientationFields.end();
        });
        if (forms.empty() && !misspeltForm) {
            r_.error(mark, name + " has no orientation; give exactly one of " +
                               joinNames(kOrientationFields));
        }
        for (std::size_t j = 1; j < forms.size(); ++j) {
            r_.error(forms[j]->keyMark(),
                     name + " has two orientations, " + quote(forms[0]->name) + " (line " +
                         std::to_string(forms[0]->keyMark().line + 1) + ") and " +
                         quote(forms[j]->name) + "; keep exactly one");
        }
        const Field* up = fields.find("up");
        const bool hasLookAt = fields.find("look_at") != nullptr;
        if (up && !hasLookAt) {
            r_.error(up->keyMark(),
                     "'up' is only used with 'look_at' (it sets the roll of an aimed camera); " +
                         name + " has no 'look_at'");
        }
        // Parse every form given, so that each one's own problems are reported;
        // the first one is the key's orientation.
        for (std::size_t j = forms.size(); j-- > 0;) {
            parseOrientation(*forms[j], up, name, state.positionValid, key);
        }
        path_.keys.push_back(key);
        keyHasForm_.push_back(!forms.empty());
    }

    /// tension, continuity, bias: numbers in [-1, 1]; the first one written is remembered
    /// for the check that some `tcb` mode uses them.
    void parseTcbFields(const Fields& fields, Keyframe& key) {
        double* targets[] = {&key.tcb.tension, &key.tcb.continuity, &key.tcb.bias};
        for (std::size_t j = 0; j < kTcbFields.size(); ++j) {
            const Field* f = fields.find(kTcbFields[j]);
            if (!f)
                continue;
            if (!firstTcbField_)
                firstTcbField_ = FieldAt{f->name, f->keyMark()};
            const std::optional<double> v =
                readNumber(f->value, f->valueMark(), quote(f->name), r_);
            if (!v)
                continue;
            if (!(*v >= -1.0 && *v <= 1.0)) {
                r_.error(f->valueMark(),
                         quote(f->name) + " must be between -1 and 1, got " + f->value.scalar());
                continue;
            }
            *targets[j] = *v;
        }
    }

    void checkTcbFieldsHaveAMode() {
        if (!firstTcbField_ || path_.orientation == OrientationMode::Tcb ||
            path_.position == PositionMode::Tcb) {
            return;
        }
        r_.error(firstTcbField_->mark,
                 quote(firstTcbField_->name) +
                     " shapes only the tcb modes (interpolation: {orientation: tcb} or "
                     "{position: tcb}); this path interpolates orientation with " +
                     std::string(toString(path_.orientation)) + " and position with " +
                     std::string(toString(path_.position)));
    }

    /// closed: true | false | append, and closing_time: T (append only).
    void parseClosed(const Field* closed, const Field* closingTime) {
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
            closing =
                readNumber(closingTime->value, closingTime->valueMark(), "'closing_time'", r_);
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
                                                       formatNumber(PathLimits::minKeySpacing) +
                                                       " s apart");
                return;
            }
        }
        if (!path_.closed || r_.hasErrors() || path_.keys.size() < 2)
            return;
        const Keyframe& first = path_.keys.front();
        if (append) {
            const double span = path_.keys.back().time - first.time;
            Keyframe closing_key = first;
            closing_key.time =
                path_.keys.back().time +
                (closing ? *closing : span / static_cast<double>(path_.keys.size() - 1));
            closing_key.where = r_.at(closed->keyMark());
            const YAML::Mark blame = closingTime ? closingTime->valueMark() : closed->valueMark();
            if (!(std::abs(closing_key.time) <= PathLimits::maxTime)) {
                r_.error(blame, "the key 'closed: append' adds would be at " +
                                    formatNumber(closing_key.time) +
                                    " s, beyond the largest time a path may use (+-" +
                                    formatNumber(PathLimits::maxTime) + " s)");
                return;
            }
            const double frames = frameCountFor(closing_key.time - first.time, path_.fps);
            if (frames > PathLimits::maxFrames) {
                r_.error(blame, "the segment 'closed: append' adds makes the path " +
                                    formatCount(frames) + " frames long at " +
                                    formatNumber(path_.fps) + " fps; a path has at most " +
                                    std::to_string(PathLimits::maxFrames) + " frames");
                return;
            }
            path_.keys.push_back(closing_key);
            keyHasForm_.push_back(true);
            return;
        }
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
            add("position by " + formatNumber(moved));
        const double turned = degrees(angleBetween(first.orientation, last.orientation));
        if (turned > kClosedToleranceDegrees)
            add("orientation by " + formatNumber(turned) + " degrees");
        if (std::fabs(last.fov - first.fov) > kClosedToleranceDegrees)
            add("fov (" + formatNumber(first.fov) + " and " + formatNumber(last.fov) + ")");
        if (first.lookAt && last.lookAt &&
            glm::length(*first.lookAt - *last.lookAt) > kClosedTolerance * scale) {
            add("look_at target by " + formatNumber(glm::length(*first.lookAt - *last.lookAt)));
        }
        if (!differences.empty()) {
            r_.error(closed->valueMark(),
                     "closed: true needs the last key to repeat the first; " +
                         describeKey(path_, path_.keys.size() - 1) + " differs from " +
                         describeKey(path_, 0) + " in " + differences +
                         ". Repeat the first key at the end, or write 'closed: append' to have "
                         "flypath add the closing segment");
        }
    }

    void parseKeyTime(const Fields& fields, const std::string& name, const YAML::Mark& mark,
                      Keyframe& key, KeyState& state) {
        const Field* time = fields.find("time");
        const Field* frame = fields.find("frame");
        if (time && frame) {
            const Field* second = time->keyMark().line > frame->keyMark().line ||
                                          (time->keyMark().line == frame->keyMark().line &&
                                           time->keyMark().column > frame->keyMark().column)
                                      ? time
                                      : frame;
            r_.error(second->keyMark(), name +
                                            " has both 'time' and 'frame'; give one (time in "
                                            "seconds, or frame as a frame number at fps)");
            state.timesValid = false;
            return;
        }
        if (!time && !frame) {
            r_.error(mark, name + " has no 'time' (seconds) or 'frame' (a frame number at fps)");
            state.timesValid = false;
            return;
        }
        std::optional<double> t;
        std::string written;
        const Field& f = time ? *time : *frame;
        if (time) {
            t = readNumber(f.value, f.valueMark(), "'time'", r_);
            if (t)
                written = "time " + f.value.scalar();
        } else {
            const std::optional<double> n = readNumber(f.value, f.valueMark(), "'frame'", r_);
            if (n && (std::floor(*n) != *n || *n < 0.0)) {
                r_.error(f.valueMark(), "'frame' must be a whole frame number (0 or more), got " +
                                            f.value.scalar() + "; use 'time' for seconds");
            } else if (n) {
                t = *n / path_.fps;
                written = "frame " + f.value.scalar() + " (" + formatNumber(*t) + " s)";
            }
        }
        if (t && std::abs(*t) > PathLimits::maxTime) {
            r_.error(f.valueMark(), name + ": " + written + " is beyond the largest key time (+-" +
                                        formatNumber(PathLimits::maxTime) + " s)");
            t.reset();
        }
        if (!t) {
            state.timesValid = false;
            return;
        }
        key.time = *t;
        if (!state.previous)
            state.firstTime = *t;
        if (state.previous && *t <= state.previous->time) {
            r_.error(f.valueMark(), name + ": " + written + " is not after " +
                                        state.previous->name + "'s " + state.previous->written +
                                        " (line " + std::to_string(state.previous->line) +
                                        "); key times must strictly increase");
            state.timesValid = false;
        } else if (state.previous && *t - state.previous->time < PathLimits::minKeySpacing) {
            r_.error(f.valueMark(), name + ": " + written + " is only " +
                                        formatNumber(*t - state.previous->time) + " s after " +
                                        state.previous->name + "'s " + state.previous->written +
                                        " (line " + std::to_string(state.previous->line) +
                                        "); keys must be at least " +
                                        formatNumber(PathLimits::minKeySpacing) + " s apart");
            state.timesValid = false;
        }
        state.previous =
            KeyState::TimedKey{*t, name, written, f.valueMark().line + 1, f.valueMark()};
    }

    /// Sets key.orientation (and the form's extra data) from one form.
    /// `positionValid`: the key's position was read, so a look_at target can be checked against it.
    void parseOrientation(const Field& f, const Field* up, const std::string& name,
                          bool positionValid, Keyframe& key) {
        if (f.name == "quaternion") {
            const auto q = readNumbers(f.value, f.valueMark(), "'quaternion'", {"w", "x", "y", "z"},
                                       "[w, x, y, z]", r_);
            if (!q)
                return;
            const Quat raw((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
            const double length =
                std::sqrt(raw.w * raw.w + raw.x * raw.x + raw.y * raw.y + raw.z * raw.z);
            if (!(length > 1e-12) || !std::isfinite(length)) {
                r_.error(f.valueMark(),
                         "'quaternion' has zero length; a rotation needs a "
                         "non-zero [w, x, y, z] (it is normalized on load)");
                return;
            }
            key.orientation = Quat(raw.w / length, raw.x / length, raw.y / length, raw.z / length);
            key.form = OrientationForm::Quaternion;
        } else if (f.name == "euler") {
            if (!expectMap(f, "'euler'", "order: YXZ, degrees: [a, b, c]", r_))
                return;
            const Fields fields(f.value, "in 'euler'", kEulerFields, r_);
            const Field* order = fields.find("order");
            const Field* degreesField = fields.find("degrees");
            if (!order)
                r_.error(f.keyMark(), "'euler' has no 'order' (for instance YXZ)");
            if (!degreesField)
                r_.error(f.keyMark(), "'euler' has no 'degrees' [a, b, c]");
            if (!order || !degreesField)
                return;
            const std::optional<EulerSequence> seq = readEulerSequence(*order, "'order'", r_);
            const auto angles =
                readNumbers(degreesField->value, degreesField->valueMark(), "'degrees'",
                            {"the first angle", "the second angle", "the third angle"},
                            "[a, b, c] in the order's axis order", r_);
            if (!seq || !angles)
                return;
            key.eulerOrder = *seq;
            key.eulerDegrees = EulerAngles((*angles)[0], (*angles)[1], (*angles)[2]);
            key.orientation = quatFromEuler(*seq, key.eulerDegrees);
            key.form = OrientationForm::Euler;
        } else if (f.name == "axis_angle") {
            if (!expectMap(f, "'axis_angle'", "axis: [x, y, z], degrees: d", r_))
                return;
            const Fields fields(f.value, "in 'axis_angle'", kAxisAngleFields, r_);
            const Field* axisField = fields.find("axis");
            const Field* degreesField = fields.find("degrees");
            if (!axisField)
                r_.error(f.keyMark(), "'axis_angle' has no 'axis' [x, y, z]");
            if (!degreesField)
                r_.error(f.keyMark(), "'axis_angle' has no 'degrees'");
            if (!axisField || !degreesField)
                return;
            const std::optional<Vec3> axis = readCoordinates(*axisField, "'axis'");
            const std::optional<double> angle =
                readNumber(degreesField->value, degreesField->valueMark(), "'degrees'", r_);
            if (!axis || !angle)
                return;
            if (!(glm::length(*axis) > 1e-12)) {
                r_.error(axisField->valueMark(), "'axis' has zero length; give a direction");
                return;
            }
            key.orientation = quatFromAxisAngle(*axis, radians(*angle));
            key.form = OrientationForm::AxisAngle;
        } else if (f.name == "look_at") {
            const std::optional<Vec3> target = readCoordinates(f, "'look_at'");
            std::optional<Vec3> upVector = Vec3(0.0, 1.0, 0.0);
            if (up) {
                upVector = readCoordinates(*up, "'up'");
                if (upVector && !(glm::length(*upVector) > 1e-12)) {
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
                r_.error(f.valueMark(), "'look_at' " + formatVec(*target) +
                                            " is the camera position; the view direction is "
                                            "undefined. Aim at a point away from the camera");
                return;
            }
            const Vec3 sine = glm::cross(glm::normalize(forward), glm::normalize(*upVector));
            if (glm::length(sine) < 1e-6) {
                if (up) {
                    r_.error(up->valueMark(), "'up' " + formatVec(*upVector) +
                                                  " is parallel to the view direction " +
                                                  formatVec(forward) +
                                                  " (from 'position' to 'look_at'); the roll "
                                                  "is undefined. Give another 'up'");
                } else {
                    r_.error(f.valueMark(), name + " looks straight along the default up +y " +
                                                "(view direction " + formatVec(forward) +
                                                "); the roll is undefined. Give an 'up'");
                }
                return;
            }
            key.orientation = lookRotation(forward, *upVector);
        }
    }

    Reporter& r_;
    std::filesystem::path fileName_;
    CameraPath path_;
    std::vector<bool> keyHasForm_;
    bool eulerOrderGiven_ = false;
    struct FieldAt {
        std::string name;
        YAML::Mark mark;
    };
    std::optional<FieldAt> firstTcbField_;  ///< the first tension/continuity/bias written
};

void sortByLocation(std::vector<Diagnostic>& diagnostics) {
    std::stable_sort(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         if (a.where.line != b.where.line)
                             return a.where.line < b.where.line;
                         return a.where.column < b.where.column;
                     });
}

}  // namespace

PathLoadResult parsePathText(const std::string& yamlText, const std::filesystem::path& fileName) {
    PathLoadResult result;
    Reporter reporter(fileName.empty() ? std::string("<path>") : fileName.string());
    YamlDocuments documents;
    try {
        documents = loadYamlDocuments(yamlText);  // YAML::LoadAll can loop forever
    } catch (const YAML::Exception& e) {
        reporter.error(e.mark, "YAML syntax error: " + e.msg);
        result.diagnostics = std::move(reporter.diagnostics());
        return result;
    }
    for (const YAML::Mark& other : documents.others) {
        reporter.error(other,
                       "a path file holds one YAML document; this is another one (after '---')");
    }
    PathParser parser(reporter, fileName);
    parser.parse(documents.first.root());
    CameraPath& path = parser.path();

    std::vector<Diagnostic> modeChecks =
        reporter.hasErrors() ? lookAtRequirementErrors(path, path.orientation, parser.keyHasForm())
                             : checkPathForMode(path, path.orientation);
    for (Diagnostic& d : modeChecks)
        reporter.diagnostics().push_back(std::move(d));

    result.diagnostics = std::move(reporter.diagnostics());
    sortByLocation(result.diagnostics);
    result.path = std::move(path);
    return result;
}

PathLoadResult loadPathFile(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readInputFile(file, "the path file", kMaxPathFileBytes);
    } catch (const Error& e) {
        // A diagnostic of the file, like its other problems.
        PathLoadResult result;
        result.path.file = file;
        SourceLocation where;
        where.file = file.string();
        result.diagnostics.push_back({Severity::Error, where, e.what()});
        return result;
    }
    return parsePathText(text, file);
}

CameraPath loadPathFileOrThrow(const std::filesystem::path& file,
                               std::vector<Diagnostic>* warnings) {
    PathLoadResult result = loadPathFile(file);
    if (hasErrors(result.diagnostics))
        throw InputError(std::move(result.diagnostics));
    if (warnings) {
        for (Diagnostic& d : result.diagnostics)
            warnings->push_back(std::move(d));
    }
    return std::move(result.path);
}

CameraPath loadPathFileForMode(const std::filesystem::path& file,
                               const std::optional<OrientationMode>& mode,
                               std::vector<Diagnostic>* warnings) {
    std::vector<Diagnostic> fileWarnings;
    CameraPath path = loadPathFileOrThrow(file, &fileWarnings);
    if (mode && *mode != path.orientation) {
        // Every warning of a valid file comes from checkPathForMode (the
        // structural checks only produce errors), so recomputing them for the
        // chosen mode loses nothing.
        fileWarnings = checkPathForMode(path, *mode);
        if (hasErrors(fileWarnings))
            throw InputError(std::move(fileWarnings));
        path.orientation = *mode;
    }
    if (warnings) {
        for (Diagnostic& d : fileWarnings)
            warnings->push_back(std::move(d));
    }
    return path;
}

}  // namespace flypath
