#include "commands/assemble_command.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "image/frame_sequence.h"
#include "image/gif_writer.h"
#include "image/sequence_assembler.h"
#include "render/output_layout.h"

namespace flypath {

namespace fs = std::filesystem;

namespace {

std::string listFrames(const std::vector<int>& frames) {
    std::string text;
    const std::size_t shown = std::min<std::size_t>(frames.size(), 10);
    for (std::size_t i = 0; i < shown; ++i)
        text += (i ? ", " : "") + std::to_string(frames[i]);
    if (frames.size() > shown)
        text += ", ... (" + std::to_string(frames.size()) + " in all)";
    return text;
}

}  // namespace

AssembleResult assembleOutputs(const AssembleOptions& options, std::ostream& out,
                               std::ostream& err) {
    const fs::path framesDir = OutputLayout(options.outDir).framesDir();
    const std::vector<FrameFile> frames = scanFrames(framesDir);
    if (frames.empty()) {
        throw Error(ExitCode::BadInput, "no frames to assemble in " + framesDir.string() +
                                            " (expected frame_NNNN.png files)");
    }
    AssembleResult result;
    result.missingFrames = missingFrames(frames);
    if (!result.missingFrames.empty()) {
        err << "flypath: warning: frames missing from " << framesDir.string() << ": "
            << listFrames(result.missingFrames) << "; assembling the " << frames.size()
            << " that are there\n";
    }
    result.gif = options.gif.value_or(options.outDir / AssembleFiles::gif);
    result.mp4 = options.mp4.value_or(options.outDir / AssembleFiles::mp4);
    result.sheet = options.sheet.value_or(options.outDir / AssembleFiles::sheet);

    SequenceOutputs outputs;
    outputs.fps = options.fps;
    outputs.startTime = options.startTime;
    outputs.sheetOptions = options.sheetOptions;
    if (!options.noGif)
        outputs.gif = result.gif;
    if (!options.noMp4)
        outputs.mp4 = result.mp4;
    if (!options.noSheet)
        outputs.sheet = result.sheet;
    for (const auto& file : {outputs.gif, outputs.mp4, outputs.sheet}) {
        if (file && !file->parent_path().empty()) {
            std::error_code ec;
            fs::create_directories(file->parent_path(), ec);
            if (ec) {
                throw Error(ExitCode::IoError,
                            "cannot create " + file->parent_path().string() + ": " + ec.message());
            }
        }
    }

    result.sequence = assembleFrames(frames, outputs, err);
    if (!result.sequence.mp4Error.empty()) {
        result.code = ExitCode::IoError;
    } else if (result.sequence.ffmpegMissing && options.mp4) {
        result.code = ExitCode::ToolMissing;
    }
    printAssembleResult(result, options.fps, out, err);
    return result;
}

void printAssembleResult(const AssembleResult& result, double fps, std::ostream& out,
                         std::ostream& err) {
    const SequenceResult& s = result.sequence;
    if (s.gif) {
        const GifTiming timing = gifTiming(fps);
        char line[200];
        if (std::abs(timing.playbackFps - fps) > 1e-9) {
            std::snprintf(line, sizeof line,
                          " (%d frames, %d/100 s each = %.4g fps; %.4g fps asked, and GIF delays "
                          "are whole hundredths of a second)",
                          s.gif->frameCount, timing.delayCentiseconds, timing.playbackFps, fps);
        } else {
            std::snprintf(line, sizeof line, " (%d frames, %d/100 s each = %.4g fps)",
                          s.gif->frameCount, timing.delayCentiseconds, timing.playbackFps);
        }
        out << "wrote " << result.gif.string() << line << '\n';
    }
    if (s.mp4Written)
        out << "wrote " << result.mp4.string() << " (" << s.frames << " frames)\n";
    if (!s.mp4Error.empty())
        err << "flypath: error: " << s.mp4Error << '\n';
    if (s.sheetWritten)
        out << "wrote " << result.sheet.string() << '\n';
}

int runAssemble(const AssembleOptions& options, std::ostream& out, std::ostream& err) {
    return static_cast<int>(assembleOutputs(options, out, err).code);
}

}  // namespace flypath
