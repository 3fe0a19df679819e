#include "render/output_layout.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>
#include <string_view>
#include <system_error>

#include "core/atomic_file.h"
#include "core/directory_names.h"
#include "core/error.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

/// chunk_FFFF-LLLL: a chunk's frames by their file numbers.
std::string chunkStem(const FrameNaming& naming, int first, int last) {
    const std::string prefix = "frame_";
    return "chunk_" + naming.stem(first).substr(prefix.size()) + "-" +
           naming.stem(last).substr(prefix.size());
}

}  // namespace

std::string FrameNaming::stem(int frame) const {
    char name[48];
    std::snprintf(name, sizeof name, "frame_%0*lld", digits,
                  static_cast<long long>(startNumber) + frame);
    return name;
}

FrameNaming FrameNaming::forFrames(int frameCount, int startNumber) {
    FrameNaming naming;
    naming.startNumber = startNumber;
    const long long last = static_cast<long long>(startNumber) + std::max(frameCount, 1) - 1;
    naming.digits = std::max(4, static_cast<int>(std::to_string(last).size()));
    return naming;
}

namespace {

/// The number a file name's digits spell, leading zeros ignored; `dir`/`name` is
/// the file, for the message.
int fileNumberOf(std::string_view digits, const fs::path& dir, std::string_view name) {
    const std::string_view significant =
        digits.substr(std::min(digits.find_first_not_of('0'), digits.size()));
    long long number = 0;
    if (significant.size() <= 10)  // 10 digits always fit in a long long
        std::from_chars(significant.data(), significant.data() + significant.size(), number);
    if (significant.size() > 10 || number > std::numeric_limits<int>::max()) {
        throw Error(ExitCode::BadInput, (dir / name).string() + ": frame number " +
                                            std::string(significant) +
                                            " is beyond the largest flypath writes (" +
                                            std::to_string(std::numeric_limits<int>::max()) + ")");
    }
    return static_cast<int>(number);
}

}  // namespace

std::string FrameName::name() const {
    char digits[16];
    const char* end = std::to_chars(digits, digits + sizeof digits, number).ptr;
    const std::size_t length = static_cast<std::size_t>(end - digits);
    std::string text = "frame_";
    if (static_cast<std::size_t>(width) > length)
        text.append(static_cast<std::size_t>(width) - length, '0');
    text.append(digits, length);
    return text += ".png";
}

std::vector<FrameName> scanFrameNames(const fs::path& dir) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        throw Error(ExitCode::BadInput, "no frames directory: " + dir.string());
    }
    std::vector<FrameName> frames;
    forEachDirectoryName(dir, ec, [&](std::string_view name, unsigned char type) {
        // frame_DIGITS.png, matched by hand: std::regex cost 10,000 instructions a file.
        constexpr std::string_view kPrefix = "frame_", kSuffix = ".png";
        if (name.size() <= kPrefix.size() + kSuffix.size() ||
            name.compare(0, kPrefix.size(), kPrefix) != 0 ||
            name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
            return;
        const std::string_view digits =
            name.substr(kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
        if (digits.find_first_not_of("0123456789") != std::string_view::npos ||
            !isRegularFileEntry(dir, name, type))
            return;
        frames.push_back({fileNumberOf(digits, dir, name), static_cast<int>(digits.size())});
    });
    if (ec)
        throw Error(ExitCode::IoError, "cannot list " + dir.string() + ": " + ec.message());
    std::sort(frames.begin(), frames.end(),
              [](const FrameName& a, const FrameName& b) { return a.number < b.number; });
    // frame_7.png and frame_0007.png name the same frame: keep one, say which.
    for (std::size_t i = 1; i < frames.size(); ++i) {
        if (frames[i].number == frames[i - 1].number) {
            throw Error(ExitCode::BadInput, "two files for frame " +
                                                std::to_string(frames[i].number) + ": " +
                                                (dir / frames[i - 1].name()).string() + " and " +
                                                (dir / frames[i].name()).string());
        }
    }
    return frames;
}

std::vector<FrameFile> scanFrames(const fs::path& dir) {
    std::vector<FrameFile> frames;
    for (const FrameName& frame : scanFrameNames(dir))
        frames.push_back({frame.number, dir / frame.name()});
    return frames;
}

fs::path OutputLayout::scene(int frame) const {
    return povDir() / (naming_.stem(frame) + ".pov");
}

fs::path OutputLayout::image(int frame) const {
    // framesDir() / NAME, built from its text once (composing paths cost 6,600
    // instructions, and status asks for each frame of a million, issue 22).
    std::string text = root_.native();
    if (!text.empty() && text.back() != '/')
        text += '/';
    text += "frames/";
    text += naming_.stem(frame);
    text += ".png";
    return fs::path(std::move(text));
}

fs::path OutputLayout::imageTemporary(int frame) const {
    return temporaryFileKeepingExtension(image(frame));
}

fs::path OutputLayout::renderState(const fs::path& imageTemporary) {
    fs::path state = imageTemporary;
    return state.replace_extension(".pov-state");
}

void OutputLayout::removeFrameTemporaries(const fs::path& imageTemporary) {
    std::error_code ec;
    fs::remove(imageTemporary, ec);
    fs::remove(renderState(imageTemporary), ec);
}

fs::path OutputLayout::log(int frame) const {
    return logsDir() / (naming_.stem(frame) + ".log");
}

fs::path OutputLayout::firstAttemptLog(int frame) const {
    return logsDir() / (naming_.stem(frame) + ".attempt1.log");
}

fs::path OutputLayout::chunkScene(int first, int last) const {
    return povDir() / (chunkStem(naming_, first, last) + ".pov");
}

fs::path OutputLayout::chunkLog(int first, int last) const {
    return logsDir() / (chunkStem(naming_, first, last) + ".log");
}

fs::path OutputLayout::blenderPose(int frame) const {
    return blenderDir() / (naming_.stem(frame) + ".py");
}

fs::path OutputLayout::blenderChunk(int first, int last) const {
    return blenderDir() / (chunkStem(naming_, first, last) + ".txt");
}

fs::path OutputLayout::chunkImageTemporary(int first, int last) const {
    // The temporary mark before the frame index POV-Ray appends, so that the
    // writer's pid stays readable (isStaleTemporary).
    fs::path name = temporaryFileFor(framesDir() / chunkStem(naming_, first, last));
    name += "_.png";
    return name;
}

void OutputLayout::create() const {
    for (const fs::path& dir : {root_, povDir(), framesDir(), logsDir()}) {
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) {
            throw Error(ExitCode::IoError,
                        "cannot create output directory '" + dir.string() + "': " + ec.message());
        }
        if (::access(dir.c_str(), W_OK) != 0) {
            throw Error(ExitCode::IoError,
                        "output directory '" + dir.string() + "' is not writable");
        }
    }
}

namespace {

bool skipDigits(std::string_view text, size_t& at) {
    const size_t start = at;
    while (at < text.size() && text[at] >= '0' && text[at] <= '9')
        ++at;
    return at > start;
}

bool consume(std::string_view text, size_t& at, std::string_view part) {
    if (text.compare(at, part.size(), part) != 0)
        return false;
    at += part.size();
    return true;
}

/// The mark of a temporary after its name: `.tmp-PID`, then `-MACHINE`
/// (core/atomic_file.h: 12 hex digits) when it has one.
bool skipTemporaryMark(std::string_view text, size_t& at) {
    if (!consume(text, at, ".tmp-") || !skipDigits(text, at))
        return false;
    size_t hex = at;
    if (consume(text, hex, "-")) {
        const size_t start = hex;
        while (hex < text.size() && std::isxdigit(static_cast<unsigned char>(text[hex])))
            ++hex;
        if (hex > start)
            at = hex;
    }
    return true;
}

/// Named as flypath names the temporaries in frames/: `frame_N.tmp-MARK.png`
/// (povray's image), `frame_N.tmp-MARK.pov-state` (its render state),
/// `frame_N.png.tmp-MARK` (a reused frame's link), and a chunk's images
/// `chunk_F-L.tmp-MARK_K.png` (render/povray/povray_backend.h). Anything else there,
/// a user's `notes.tmp-12.pov-state` say, is left alone.
bool isFrameTemporaryName(std::string_view name) {
    size_t at = 0;
    if (consume(name, at, "chunk_")) {
        if (!skipDigits(name, at) || !consume(name, at, "-") || !skipDigits(name, at) ||
            !skipTemporaryMark(name, at) || !consume(name, at, "_"))
            return false;
        skipDigits(name, at);  // POV-Ray's frame index (none in its state file's name)
        const std::string_view rest = name.substr(at);
        return rest == ".png" || rest == ".pov-state";
    }
    if (!consume(name, at, "frame_") || !skipDigits(name, at))
        return false;
    const size_t afterFrame = at;
    if (consume(name, at, ".png") && skipTemporaryMark(name, at) && at == name.size())
        return true;
    at = afterFrame;
    if (!skipTemporaryMark(name, at))
        return false;
    const std::string_view rest = name.substr(at);
    return rest == ".png" || rest == ".pov-state";
}

/// Whether a name has the mark every temporary's name has (temporaryFileFor): a path
/// is made only for those, of the million names in a long render's frames/ or pov/.
bool mayBeTemporary(std::string_view name) {
    return name.find(".tmp-") != std::string_view::npos;
}

}  // namespace

void OutputLayout::removeStaleTemporaries() const {
    for (const fs::path& dir : {root_, povDir(), framesDir(), blenderDir()}) {
        const bool frames = dir == framesDir();
        std::vector<fs::path> stale;  // removed after the listing, not during it
        std::error_code ec;
        forEachDirectoryName(dir, ec, [&](std::string_view name, unsigned char) {
            if (!mayBeTemporary(name) || (frames && !isFrameTemporaryName(name)))
                return;
            fs::path file = dir / name;
            if (isStaleTemporary(file))
                stale.push_back(std::move(file));
        });
        for (const fs::path& file : stale)
            fs::remove(file, ec);
    }
}

void OutputLayout::removeOwnTemporaries() const {
    std::vector<fs::path> own;  // removed after the listing, not during it
    std::error_code ec;
    const fs::path dir = framesDir();
    forEachDirectoryName(dir, ec, [&](std::string_view name, unsigned char) {
        if (!mayBeTemporary(name))
            return;
        fs::path file = dir / name;
        if (isOwnTemporary(file))
            own.push_back(std::move(file));
    });
    for (const fs::path& file : own)
        fs::remove(file, ec);
}

}  // namespace flypath

namespace flypath {

void OutputLayout::removeFrame(int frame) const {
    std::error_code ec;
    for (const fs::path& file : {image(frame), scene(frame), log(frame), firstAttemptLog(frame)})
        fs::remove(file, ec);
}

}  // namespace flypath
