#include "image/gif_writer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_format.h"
#include "core/quoting.h"
#include "image/frame_sequence.h"
#include "image/video_writer.h"

namespace flypath {

namespace fs = std::filesystem;

GifTiming gifTiming(double fps) {
    if (!(fps > 0.0) || !std::isfinite(fps)) {
        throw Error(ExitCode::BadInput, "fps must be positive, got " + std::to_string(fps));
    }
    GifTiming timing;
    const double delay = std::round(100.0 / fps);
    timing.delayCentiseconds = delay < 2.0 ? 2 : delay > 65535.0 ? 65535 : static_cast<int>(delay);
    timing.playbackFps = 100.0 / timing.delayCentiseconds;
    return timing;
}

GifInfo inspectGif(const fs::path& file) {
    auto input = OIIO::ImageInput::open(file.string());
    if (!input) {
        throw Error(ExitCode::IoError,
                    "cannot read GIF " + file.string() + ": " + OIIO::geterror());
    }
    GifInfo info;
    info.width = input->spec().width;
    info.height = input->spec().height;
    info.loopCount = input->spec().get_int_attribute("oiio:LoopCount", -1);
    bool delaysAgree = true;
    bool delaysKnown = true;
    int delay = -1;
    while (input->seek_subimage(info.frameCount, 0)) {
        const OIIO::ImageSpec& spec = input->spec();
        int frameDelay = -1;
        if (const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond")) {
            if (fps->type() == OIIO::TypeRational) {
                const int* r = static_cast<const int*>(fps->data());
                // OpenImageIO reports a delay of d hundredths as 100/d.
                if (r[0] > 0 && r[1] > 0)
                    frameDelay = static_cast<int>(std::lround(100.0 * r[1] / r[0]));
            }
        }
        if (info.frameCount == 0) {
            delay = frameDelay;
            info.minDelayCentiseconds = info.maxDelayCentiseconds = frameDelay;
        } else if (frameDelay != delay) {
            delaysAgree = false;
        }
        delaysKnown = delaysKnown && frameDelay > 0;
        info.minDelayCentiseconds = std::min(info.minDelayCentiseconds, frameDelay);
        info.maxDelayCentiseconds = std::max(info.maxDelayCentiseconds, frameDelay);
        info.totalDelayCentiseconds += frameDelay;
        ++info.frameCount;
    }
    info.delayCentiseconds = delaysAgree ? delay : -1;
    if (!delaysKnown)
        info.minDelayCentiseconds = -1;
    return info;
}

GifWriter::GifWriter(fs::path file, int width, int height, double fps)
    : file_(std::move(file)),
      temporary_(temporarySibling(file_)),
      width_(width),
      height_(height),
      timing_(gifTiming(fps)) {
    if (width < 1 || height < 1)
        throw Error(ExitCode::BadInput, "GIF frames must not be empty");
    output_ = OIIO::ImageOutput::create("gif");
    if (!output_) {
        throw Error(ExitCode::IoError, "OpenImageIO has no GIF writer: " + OIIO::geterror());
    }
}

GifWriter::~GifWriter() {
    if (output_) {
        output_->close();
        output_.reset();
        std::error_code ignored;
        fs::remove(temporary_, ignored);
    }
}

void GifWriter::append(const OIIO::ImageBuf& frame) {
    if (!output_)
        throw Error(ExitCode::IoError, "GIF " + file_.string() + " is already finished");
    const OIIO::ImageSpec& in = frame.spec();
    if (in.width != width_ || in.height != height_ || in.nchannels != 3) {
        throw Error(ExitCode::BadInput,
                    "GIF frame " + std::to_string(frames_) + " is " + std::to_string(in.width) +
                        "x" + std::to_string(in.height) + ", expected " + std::to_string(width_) +
                        "x" + std::to_string(height_) + " RGB");
    }
    OIIO::ImageSpec spec(width_, height_, 3, OIIO::TypeDesc::UINT8);
    // A rational, not a float: OpenImageIO derives the delay from it and
    // reports it back the same way (see the header).
    const int rate[2] = {100, timing_.delayCentiseconds};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("oiio:LoopCount", 0);
    const bool opened =
        frames_ == 0 ? output_->open(temporary_.string(), spec, OIIO::ImageOutput::Create)
                     : output_->open(temporary_.string(), spec, OIIO::ImageOutput::AppendSubimage);
    if (!opened || !frame.write(output_.get())) {
        const std::string why = output_->geterror() + frame.geterror();
        throw Error(ExitCode::IoError, "cannot write GIF " + file_.string() + ": " + why);
    }
    ++frames_;
}

GifInfo GifWriter::finish() {
    if (!output_)
        throw Error(ExitCode::IoError, "GIF " + file_.string() + " is already finished");
    if (frames_ == 0)
        throw Error(ExitCode::BadInput, "a GIF needs at least one frame");
    const bool closed = output_->close();
    const std::string closeError = output_->geterror();
    output_.reset();
    auto fail = [this](const std::string& why) {
        std::error_code ignored;
        fs::remove(temporary_, ignored);
        return Error(ExitCode::IoError, "GIF check failed for " + file_.string() + ": " + why);
    };
    if (!closed)
        throw fail("cannot close: " + closeError);

    const GifInfo info = inspectGif(temporary_);
    if (info.frameCount != frames_) {
        throw fail(std::to_string(frames_) + " frames written, " + std::to_string(info.frameCount) +
                   " read back");
    }
    if (info.width != width_ || info.height != height_) {
        throw fail("size read back " + std::to_string(info.width) + "x" +
                   std::to_string(info.height));
    }
    if (info.delayCentiseconds != timing_.delayCentiseconds) {
        throw fail("frame delay read back " + std::to_string(info.delayCentiseconds) +
                   " cs, written " + std::to_string(timing_.delayCentiseconds) + " cs");
    }
    if (info.loopCount != 0) {
        throw fail("loop count read back " + std::to_string(info.loopCount) + ", expected 0");
    }
    try {
        syncFile(temporary_);
    } catch (const Error& e) {
        throw fail(e.what());
    }
    std::error_code ec;
    fs::rename(temporary_, file_, ec);
    if (ec)
        throw fail("cannot rename into place: " + ec.message());
    return info;
}

bool delaysAverage(const GifInfo& info, double fps) {
    const double exact = 100.0 / fps;
    const int lowest = std::max(2, static_cast<int>(std::floor(exact)));
    const int highest = std::max(2, static_cast<int>(std::ceil(exact)));
    return info.minDelayCentiseconds >= lowest && info.maxDelayCentiseconds <= highest &&
           std::abs(static_cast<double>(info.totalDelayCentiseconds) - info.frameCount * exact) <=
               2.0;
}

FfmpegGifWriter::FfmpegGifWriter(fs::path file, int width, int height, double fps)
    : file_(std::move(file)),
      temporary_(temporarySibling(file_)),
      list_(temporarySibling(fs::path(file_).replace_extension(".frames.txt"))),
      palette_(temporarySibling(fs::path(file_).replace_extension(".palette.png"))),
      width_(width),
      height_(height),
      fps_(fps) {
    if (width < 1 || height < 1)
        throw Error(ExitCode::BadInput, "GIF frames must not be empty");
    if (!(fps > 0.0) || fps > kFfmpegGifMaxFps)
        throw Error(ExitCode::BadInput, "ffmpeg's GIF needs a rate in (0, 50] fps");
    const std::optional<fs::path> ffmpeg = findFfmpeg();
    if (!ffmpeg)
        throw Error(ExitCode::ToolMissing, ffmpegMissingMessage());
    ffmpeg_ = *ffmpeg;
    listOut_.open(list_, std::ios::binary | std::ios::trunc);
    if (!listOut_)
        throw Error(ExitCode::IoError, "cannot write " + list_.string());
    listOut_ << "ffconcat version 1.0\n";
}

FfmpegGifWriter::~FfmpegGifWriter() {
    if (!finished_)
        removeTemporaries();
}

void FfmpegGifWriter::removeTemporaries() {
    listOut_.close();
    std::error_code ignored;
    for (const fs::path& file : {temporary_, list_, palette_})
        fs::remove(file, ignored);
}

void FfmpegGifWriter::append(const fs::path& frameFile) {
    // Relative to the list's folder, where ffmpeg runs: OUTDIR's own name (which may hold a
    // line break, which the list cannot carry) stays out of the list.
    const fs::path absolute = fs::absolute(frameFile).lexically_normal();
    const fs::path relative =
        absolute.lexically_relative(fs::absolute(list_).lexically_normal().parent_path());
    listOut_ << "file " << ffmpegConcatQuoted((relative.empty() ? absolute : relative).string())
             << "\n";
    if (!listOut_)
        throw Error(ExitCode::IoError, "cannot write " + list_.string());
    ++frames_;
}

GifInfo FfmpegGifWriter::finish(const std::function<bool()>& interrupted) {
    if (frames_ == 0)
        throw Error(ExitCode::BadInput, "a GIF needs at least one frame");
    listOut_.close();
    auto fail = [this](const std::string& why) {
        removeTemporaries();
        finished_ = true;
        return Error(ExitCode::IoError, "cannot write GIF " + file_.string() + ": " + why);
    };
    if (!listOut_)
        throw fail("cannot write " + list_.string());
    // ffmpeg runs in the GIF's folder and is given file names alone: a folder's name is
    // data to flypath but not to ffmpeg, which reads '#' and '?' in a path as a URL's and
    // '%d' in an image2 name as a pattern.
    const fs::path folder = fs::absolute(file_).parent_path();
    const std::vector<std::string> input = {"-f", "concat", "-safe",
                                            "0",  "-i",     list_.filename().string()};
    std::vector<std::string> palette = {"-vf", "palettegen", "-f", "image2",
                                        palette_.filename().string()};
    // Frame i at i / fps exactly (settb, setpts): the GIF muxer rounds each
    // time to hundredths, so the delays average the rate.
    const std::string rate = exactText(fps_);  // as ffmpeg reads it: 17 digits
    // The last frame's delay brings the total to round(100 N / fps) too
    // (ffmpeg would round its duration on its own).
    const auto shownAt = [this](int frame) { return std::lround(100.0 * frame / fps_); };
    const long finalDelay = std::max(2L, shownAt(frames_) - shownAt(frames_ - 1));
    std::vector<std::string> gif = {"-i",
                                    palette_.filename().string(),
                                    "-final_delay",
                                    std::to_string(finalDelay),
                                    "-lavfi",
                                    "[0:v]settb=1/(" + rate + "),setpts=N[v];[v][1:v]paletteuse",
                                    "-r",
                                    rate,
                                    "-loop",
                                    "0",
                                    "-f",
                                    "gif",
                                    temporary_.filename().string()};
    for (std::vector<std::string>* pass : {&palette, &gif}) {
        std::vector<std::string> argv = {ffmpeg_.string(), "-hide_banner", "-loglevel",
                                         "error",          "-nostdin",     "-y"};
        argv.insert(argv.end(), input.begin(), input.end());
        argv.insert(argv.end(), pass->begin(), pass->end());
        std::string messages;
        const ExitStatus status = runFfmpeg(
            argv, interrupted, messages,
            [this] {
                removeTemporaries();
                finished_ = true;
            },
            folder);
        if (!status.ok())
            throw fail("ffmpeg " + status.describe() + (messages.empty() ? "" : ":\n" + messages));
    }
    GifInfo info;
    try {
        syncFile(temporary_);
        info = inspectGif(temporary_);
    } catch (const Error& e) {
        throw fail(e.what());
    }
    info.writtenByFfmpeg = true;
    if (info.frameCount != frames_) {
        throw fail(std::to_string(frames_) + " frames given, " + std::to_string(info.frameCount) +
                   " read back");
    }
    if (info.width != width_ || info.height != height_) {
        throw fail("size read back " + std::to_string(info.width) + "x" +
                   std::to_string(info.height));
    }
    if (!delaysAverage(info, fps_)) {
        throw fail("frame delays read back from " + std::to_string(info.minDelayCentiseconds) +
                   " to " + std::to_string(info.maxDelayCentiseconds) + " cs, " +
                   std::to_string(info.totalDelayCentiseconds) + " cs in all, for " +
                   std::to_string(frames_) + " frames at " + rate + " fps");
    }
    if (info.loopCount != 0)
        throw fail("loop count read back " + std::to_string(info.loopCount) + ", expected 0");
    std::error_code ec;
    fs::rename(temporary_, file_, ec);
    if (ec)
        throw fail("cannot rename into place: " + ec.message());
    std::error_code ignored;
    fs::remove(list_, ignored);
    fs::remove(palette_, ignored);
    finished_ = true;
    return info;
}

}  // namespace flypath
