#pragma once
// Synthetic frames for the image tests, written into the build tree.

#include <cstdio>
#include <filesystem>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "image/video_writer.h"
#include "render_test_support.h"  // freshOutputDir, test_skip.h
#include "scoped_env.h"

/// Ends the running case as skipped when ffmpeg is not on PATH (test_skip.h).
#define FLYPATH_SKIP_WITHOUT_FFMPEG() \
    FLYPATH_SKIP_UNLESS(::flypath::findFfmpeg().has_value(), "ffmpeg", "apt-get install ffmpeg")

namespace flypath::test {

/// A frame that differs from its neighbours: a background that darkens with i
/// and a bright square that moves right.
inline OIIO::ImageBuf syntheticFrame(int i, int width, int height) {
    OIIO::ImageBuf frame(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
    const float shade = 0.2f + 0.6f * static_cast<float>(i % 10) / 10.0f;
    const float background[3] = {shade, 0.3f, 1.0f - shade};
    OIIO::ImageBufAlgo::fill(frame, background);
    const int size = std::max(2, height / 4);
    const int x = (i * 3) % std::max(1, width - size);
    const float square[3] = {1.0f, 1.0f, 0.0f};
    OIIO::ImageBufAlgo::fill(frame, square, OIIO::ROI(x, x + size, size, 2 * size, 0, 1, 0, 3));
    return frame;
}

/// Writes frames 0 .. count-1 as DIR/frame_NNNN.png.
inline void writeSyntheticFrames(const std::filesystem::path& dir, int count, int width,
                                 int height) {
    std::filesystem::create_directories(dir);
    for (int i = 0; i < count; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        syntheticFrame(i, width, height).write((dir / name).string());
    }
}

/// Runs a shell command and returns its standard output, trailing newlines
/// and spaces cut (for ffprobe's answers).
inline std::string captureOutput(const std::string& command) {
    std::string text;
    if (std::FILE* p = ::popen(command.c_str(), "r")) {
        char buffer[256];
        while (std::fgets(buffer, sizeof buffer, p))
            text += buffer;
        ::pclose(p);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    return text;
}

}  // namespace flypath::test
