#include "render/output_layout.h"

#include <unistd.h>

#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "pov/scene_writer.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path OutputLayout::scene(int frame) const {
    return povDir() / (frameStem(frame) + ".pov");
}

fs::path OutputLayout::image(int frame) const {
    return framesDir() / (frameStem(frame) + ".png");
}

fs::path OutputLayout::imageTemporary(int frame) const {
    return temporaryFileKeepingExtension(image(frame));
}

fs::path OutputLayout::log(int frame) const {
    return logsDir() / (frameStem(frame) + ".log");
}

fs::path OutputLayout::firstAttemptLog(int frame) const {
    return logsDir() / (frameStem(frame) + ".attempt1.log");
}

namespace {

std::string chunkStem(int first, int last) {
    // frame_FFFF -> chunk_FFFF-LLLL
    return "chunk_" + frameStem(first).substr(6) + "-" + frameStem(last).substr(6);
}

}  // namespace

fs::path OutputLayout::chunkScene(int first, int last) const {
    return povDir() / (chunkStem(first, last) + ".pov");
}

fs::path OutputLayout::chunkLog(int first, int last) const {
    return logsDir() / (chunkStem(first, last) + ".log");
}

fs::path OutputLayout::blenderPose(int frame) const {
    return blenderDir() / (frameStem(frame) + ".py");
}

fs::path OutputLayout::blenderChunk(int first, int last) const {
    return blenderDir() / (chunkStem(first, last) + ".txt");
}

fs::path OutputLayout::chunkImageTemporary(int first, int last) const {
    // The temporary mark before the frame index POV-Ray appends, so that the
    // writer's pid stays readable (isStaleTemporary).
    fs::path name = temporaryFileFor(framesDir() / chunkStem(first, last));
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

void OutputLayout::removeStaleTemporaries() const {
    for (const fs::path& dir : {root_, povDir(), framesDir()}) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            if (isStaleTemporary(entry.path()))
                fs::remove(entry.path(), ec);
        }
    }
}

void OutputLayout::removeOwnTemporaries() const {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(framesDir(), ec)) {
        if (isOwnTemporary(entry.path()))
            fs::remove(entry.path(), ec);
    }
}

}  // namespace flypath
