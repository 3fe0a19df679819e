#include "image/sequence_assembler.h"

#include <functional>

#include "core/error.h"
#include "core/messages.h"
#include "image/video_writer.h"

namespace flypath {

SequenceAssembler::SequenceAssembler(SequenceOutputs outputs, int frameCount,
                                     std::ostream& warnings)
    : outputs_(std::move(outputs)), frameCount_(frameCount), warnings_(warnings) {
    if (frameCount < 1)
        throw Error(ExitCode::BadInput, "no frames to assemble");
    if (!(outputs_.fps > 0.0))
        throw Error(ExitCode::BadInput, "fps must be positive");
}

SequenceAssembler::~SequenceAssembler() = default;

void SequenceAssembler::open(int width, int height, bool haveFile) {
    width_ = width;
    height_ = height;
    if (outputs_.gif) {
        if (outputs_.gifWithFfmpeg && haveFile && outputs_.fps <= kFfmpegGifMaxFps &&
            findFfmpeg()) {
            ffmpegGif_ =
                std::make_unique<FfmpegGifWriter>(*outputs_.gif, width, height, outputs_.fps);
        } else {
            gif_ = std::make_unique<GifWriter>(*outputs_.gif, width, height, outputs_.fps);
        }
    }
    if (outputs_.sheet) {
        sheet_ = std::make_unique<ContactSheet>(frameCount_, width, height, outputs_.sheetOptions);
    }
    if (outputs_.mp4) {
        try {
            video_ = std::make_unique<VideoWriter>(*outputs_.mp4, width, height, outputs_.fps,
                                                   outputs_.crf);
        } catch (const Error& e) {
            if (e.code() != ExitCode::ToolMissing)
                throw;
            result_.ffmpegMissing = true;
            warn(warnings_) << e.what() << '\n';
        }
    }
}

void SequenceAssembler::step(const std::string& what) const {
    if (outputs_.onStep)
        outputs_.onStep(what);
}

void SequenceAssembler::add(const OIIO::ImageBuf& frame, int frameNumber,
                            const std::filesystem::path& file) {
    if (added_ >= frameCount_) {
        throw Error(ExitCode::BadInput,
                    "more frames than the " + std::to_string(frameCount_) + " announced");
    }
    if (added_ == 0)
        open(frame.spec().width, frame.spec().height, !file.empty());
    if (frame.spec().width != width_ || frame.spec().height != height_) {
        throw Error(ExitCode::BadInput, "frame " + std::to_string(frameNumber) +
                                            (file.empty() ? "" : " (" + file.string() + ")") +
                                            " is " + std::to_string(frame.spec().width) + "x" +
                                            std::to_string(frame.spec().height) +
                                            ", the sequence's first is " + std::to_string(width_) +
                                            "x" + std::to_string(height_));
    }
    if (gif_)
        gif_->append(frame);
    if (ffmpegGif_) {
        if (file.empty())
            throw InternalError("ffmpeg's GIF needs every frame's file");
        ffmpegGif_->append(file);
    }
    if (sheet_) {
        sheet_->add(added_, frame, frameNumber,
                    outputs_.startTime + frameNumber / outputs_.labelFps.value_or(outputs_.fps));
    }
    if (video_) {
        try {
            video_->append(frame);
        } catch (const Error& e) {
            result_.mp4Error = e.what();
            video_.reset();
        }
    }
    ++added_;
}

SequenceResult SequenceAssembler::finish() {
    if (added_ != frameCount_) {
        throw Error(ExitCode::BadInput, std::to_string(added_) + " frames added, " +
                                            std::to_string(frameCount_) + " announced");
    }
    result_.frames = added_;
    if (video_) {
        step("MP4");
        try {
            video_->finish(outputs_.interrupted);
            result_.mp4Written = true;
        } catch (const Error& e) {
            if (e.code() == ExitCode::Interrupted)
                throw;
            result_.mp4Error = e.what();
        }
        video_.reset();
    }
    // Each output is finished whatever became of the others (a full disk may
    // leave room for one); the failures are thrown together at the end.
    std::string failures;
    const auto attempt = [&failures](const std::function<void()>& finishOne) {
        try {
            finishOne();
        } catch (const Error& e) {
            if (e.code() == ExitCode::Interrupted)
                throw;
            failures += (failures.empty() ? "" : "; ") + std::string(e.what());
        }
    };
    if (sheet_) {
        step("contact sheet");
        attempt([this] {
            sheet_->write(*outputs_.sheet);
            result_.sheetWritten = true;
        });
        sheet_.reset();
    }
    if (gif_) {
        step("GIF");
        attempt([this] { result_.gif = gif_->finish(); });
        gif_.reset();
    }
    if (ffmpegGif_) {
        step("GIF (ffmpeg: palette, then frames)");
        attempt([this] { result_.gif = ffmpegGif_->finish(outputs_.interrupted); });
        ffmpegGif_.reset();
    }
    if (!failures.empty()) {
        if (!result_.mp4Error.empty())
            failures += "; " + result_.mp4Error;
        throw Error(ExitCode::IoError, failures);
    }
    return result_;
}

SequenceResult assembleFrames(const std::vector<FrameFile>& frames, const SequenceOutputs& outputs,
                              std::ostream& warnings) {
    SequenceAssembler assembler(outputs, static_cast<int>(frames.size()), warnings);
    for (const FrameFile& f : frames)
        assembler.add(readRgbImage(f.file), f.number, f.file);
    return assembler.finish();
}

}  // namespace flypath
