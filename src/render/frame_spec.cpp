#include "render/frame_spec.h"

#include <algorithm>
#include <charconv>

#include "core/error.h"
#include "path/camera_path.h"

namespace flypath {

namespace {

[[noreturn]] void badSpec(std::string_view spec, std::string_view item, const std::string& why) {
    throw Error(ExitCode::BadInput, "--frames '" + std::string(spec) + "': '" + std::string(item) +
                                        "' " + why + " (expected e.g. 0-99, 0-99x2 or 5,9,20-30)");
}

// A whole non-negative decimal number: no sign, no spaces, no trailing text.
bool parseCount(std::string_view text, int& value) {
    if (text.empty())
        return false;
    for (const char c : text) {
        if (c < '0' || c > '9')
            return false;
    }
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

void parseImageSize(std::string_view text, int& width, int& height) {
    const size_t x = text.find('x');
    int w = 0;
    int h = 0;
    if (x == std::string_view::npos || !parseCount(text.substr(0, x), w) ||
        !parseCount(text.substr(x + 1), h) || w < 1 || h < 1) {
        throw Error(ExitCode::BadInput,
                    "--size '" + std::string(text) + "': expected WIDTHxHEIGHT, e.g. 320x240");
    }
    if (static_cast<long long>(w) * h > PathLimits::maxPixels) {
        throw Error(ExitCode::BadInput, "--size '" + std::string(text) +
                                            "': " + std::to_string(static_cast<long long>(w) * h) +
                                            " pixels; POV-Ray counts pixels in a 32-bit int, so "
                                            "a frame has at most " +
                                            std::to_string(PathLimits::maxPixels));
    }
    width = w;
    height = h;
}

long long countFrames(const std::vector<FrameRange>& ranges) {
    long long count = 0;
    for (const FrameRange& r : ranges)
        count += static_cast<long long>(r.last) - r.first + 1;
    return count;
}

std::string describeFrameRanges(const std::vector<FrameRange>& ranges, std::size_t maxShown) {
    std::string text;
    for (std::size_t i = 0; i < ranges.size() && i < maxShown; ++i) {
        text += i ? ", " : "";
        text += std::to_string(ranges[i].first);
        if (ranges[i].last != ranges[i].first)
            text += "-" + std::to_string(ranges[i].last);
    }
    if (ranges.size() > maxShown)
        text += ", ...";
    return text;
}

std::vector<FrameRange> frameRanges(const std::vector<int>& frames) {
    std::vector<FrameRange> ranges;
    for (const int frame : frames) {
        if (!ranges.empty() && ranges.back().last + 1 == frame)
            ranges.back().last = frame;
        else
            ranges.push_back({frame, frame});
    }
    return ranges;
}

std::string formatFrameSpec(const std::vector<int>& frames) {
    std::string spec;
    for (std::size_t i = 0; i < frames.size();) {
        // The longest run with one step from here; three or more frames (two
        // when consecutive) make a range.
        std::size_t end = i + 1;
        const long long step =
            end < frames.size() ? static_cast<long long>(frames[end]) - frames[i] : 0;
        while (end < frames.size() && static_cast<long long>(frames[end]) - frames[end - 1] == step)
            ++end;
        const std::size_t length = end - i;
        spec += spec.empty() ? "" : ",";
        if (length >= 3 || (length == 2 && step == 1)) {
            spec += std::to_string(frames[i]) + "-" + std::to_string(frames[end - 1]);
            if (step != 1)
                spec += "x" + std::to_string(step);
            i = end;
        } else {
            spec += std::to_string(frames[i]);
            ++i;
        }
    }
    return spec;
}

std::vector<int> allFrames(int frameCount) {
    std::vector<int> frames(static_cast<size_t>(std::max(frameCount, 0)));
    for (size_t i = 0; i < frames.size(); ++i)
        frames[i] = static_cast<int>(i);
    return frames;
}

std::vector<int> parseFrameSpec(std::string_view spec, int frameCount, std::string* cut) {
    if (spec.empty())
        badSpec(spec, spec, "is empty");
    std::vector<int> frames;
    std::string cutItems;
    size_t start = 0;
    while (start <= spec.size()) {
        const size_t comma = std::min(spec.find(',', start), spec.size());
        const std::string_view item = spec.substr(start, comma - start);
        start = comma + 1;
        if (item.empty())
            badSpec(spec, item, "is an empty item");

        int first = 0;
        int last = 0;
        int step = 1;
        const size_t dash = item.find('-');
        if (dash == std::string_view::npos) {
            if (!parseCount(item, first))
                badSpec(spec, item, "is not a frame number");
            last = first;
        } else {
            const std::string_view rangeEnd = item.substr(dash + 1);
            const size_t x = rangeEnd.find('x');
            if (!parseCount(item.substr(0, dash), first) ||
                !parseCount(rangeEnd.substr(0, x), last)) {
                badSpec(spec, item, "is not a range A-B of frame numbers");
            }
            if (x != std::string_view::npos &&
                (!parseCount(rangeEnd.substr(x + 1), step) || step < 1)) {
                badSpec(spec, item, "has a step that is not a whole number >= 1");
            }
            if (last < first)
                badSpec(spec, item, "ends before it starts");
        }
        if (first != last && first < frameCount && last >= frameCount) {
            cutItems += (cutItems.empty() ? "'" : ", '") + std::string(item) + "'";
            last = frameCount - 1;
        }
        if (last >= frameCount) {
            badSpec(spec, item,
                    "is out of range: the path has " + std::to_string(frameCount) + " frames (0-" +
                        std::to_string(frameCount - 1) + ")");
        }
        for (long frame = first; frame <= last; frame += step) {
            frames.push_back(static_cast<int>(frame));
        }
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    if (cut && !cutItems.empty()) {
        *cut = "--frames: " + cutItems + " cut at the last frame, " +
               std::to_string(frameCount - 1) + " (the path has " + std::to_string(frameCount) +
               " frames)";
    }
    return frames;
}

int chunkCount(std::size_t frameCount, int chunkSize) {
    const std::size_t size = static_cast<std::size_t>(std::max(chunkSize, 1));
    return static_cast<int>((frameCount + size - 1) / size);
}

std::vector<int> frameChunk(const std::vector<int>& selection, int chunkSize, int chunkIndex) {
    if (chunkSize < 1 || chunkIndex < 0 || chunkIndex >= chunkCount(selection.size(), chunkSize))
        return {};
    const std::size_t begin = static_cast<std::size_t>(chunkIndex) * chunkSize;
    const std::size_t end = std::min(selection.size(), begin + chunkSize);
    return {selection.begin() + static_cast<long>(begin),
            selection.begin() + static_cast<long>(end)};
}

}  // namespace flypath
