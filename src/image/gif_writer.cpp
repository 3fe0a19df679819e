#include "image/gif_writer.h"

#include <cmath>
#include <string>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "core/error.h"
#include "image/frame_sequence.h"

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
    int delay = -1;
    while (input->seek_subimage(info.frameCount, 0)) {
        const OIIO::ImageSpec& spec = input->spec();
        int frameDelay = -1;
        if (const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond")) {
            if (fps->type() == OIIO::TypeRational) {
                const int* r = static_cast<const int*>(fps->data());
                // OpenImageIO reports a delay of d hundredths as 100/d.
                if (r[0] == 100 && r[1] > 0)
                    frameDelay = r[1];
            }
        }
        if (info.frameCount == 0) {
            delay = frameDelay;
        } else if (frameDelay != delay) {
            delaysAgree = false;
        }
        ++info.frameCount;
    }
    info.delayCentiseconds = delaysAgree ? delay : -1;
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
    std::error_code ec;
    fs::rename(temporary_, file_, ec);
    if (ec)
        throw fail("cannot rename into place: " + ec.message());
    return info;
}

}  // namespace flypath
