#pragma once
/// Animated GIFs through OpenImageIO's GIF writer, one frame at a time.
///
/// GIF stores a frame's delay in whole hundredths of a second, and
/// OpenImageIO 2.4 writes one delay for the whole file, from the first
/// frame's `FramesPerSecond` (truncated: 100/fps). flypath chooses the delay
/// itself, d = round(100 / fps) but at least 2 (browsers play 0 and 1 as 10),
/// and writes `FramesPerSecond` as the rational 100/d, which OpenImageIO turns
/// back into exactly d. So fps that divide 100 (1, 2, 4, 5, 10, 20, 25, 50)
/// play exactly; others play at 100/d fps: 24 -> 4 cs = 25 fps, 30 -> 3 cs =
/// 33.3 fps, 60 -> 2 cs = 50 fps.

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>

#include <OpenImageIO/imagebuf.h>

#include "image/sequence_types.h"

namespace flypath {

/// The delay a GIF gets for `fps`, and the rate it really plays at.
struct GifTiming {
    int delayCentiseconds = 4;
    double playbackFps = 25.0;
};
GifTiming gifTiming(double fps);

/// The highest rate ffmpeg's GIF gets: above it a frame's delay would be 1/100 s,
/// which browsers play as 10/100.
inline constexpr double kFfmpegGifMaxFps = 50.0;

/// Reads every frame of `file` (one at a time) and reports what it holds.
/// Throws Error(IoError) when it cannot be read.
GifInfo inspectGif(const std::filesystem::path& file);

/// Writes an animated, looping GIF frame by frame. The file appears under its
/// name only after finish() has read it back and checked it; until then it is
/// a temporary, removed if the writer is destroyed unfinished.
class GifWriter {
  public:
    GifWriter(std::filesystem::path file, int width, int height, double fps);
    ~GifWriter();
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    /// Appends one RGB frame of the size given to the constructor.
    void append(const OIIO::ImageBuf& frame);
    /// Closes the file, reads it back and checks the frame count, the size,
    /// the delay and the looping; throws Error(IoError) naming what is wrong.
    GifInfo finish();

    int framesWritten() const { return frames_; }
    const GifTiming& timing() const { return timing_; }

  private:
    std::filesystem::path file_;
    std::filesystem::path temporary_;
    int width_, height_;
    GifTiming timing_;
    int frames_ = 0;
    std::unique_ptr<OIIO::ImageOutput> output_;
};

}  // namespace flypath

namespace flypath {

/// Writes an animated, looping GIF with ffmpeg from the frames' files: a
/// palette made from every frame (palettegen), then the frames mapped to it
/// (paletteuse). Frame i is shown from round(100 i / fps) hundredths of a
/// second, so the delays differ by at most one hundredth and average the exact
/// rate (24 fps: 4, 4, 4, 5, ...). Constant memory: ffmpeg reads the frames
/// from a list of files, twice. The file appears only after finish() has read
/// it back and checked it; until then it is a temporary, removed if the
/// writer is destroyed unfinished. For rates up to kFfmpegGifMaxFps.
class FfmpegGifWriter {
  public:
    /// Throws Error(ToolMissing) when ffmpeg is not on PATH.
    FfmpegGifWriter(std::filesystem::path file, int width, int height, double fps);
    ~FfmpegGifWriter();
    FfmpegGifWriter(const FfmpegGifWriter&) = delete;
    FfmpegGifWriter& operator=(const FfmpegGifWriter&) = delete;

    /// Appends the next frame, a file of the constructor's size.
    void append(const std::filesystem::path& frameFile);
    /// Runs ffmpeg's two passes, reads the GIF back and checks the frame
    /// count, the size, the delays and the looping; throws Error(IoError)
    /// naming what is wrong, Error(Interrupted) when `interrupted` turns true
    /// while ffmpeg runs (ffmpeg stopped, temporaries removed).
    GifInfo finish(const std::function<bool()>& interrupted);

  private:
    void removeTemporaries();
    std::filesystem::path file_, temporary_, list_, palette_;
    std::filesystem::path ffmpeg_;
    int width_, height_;
    double fps_;
    int frames_ = 0;
    std::ofstream listOut_;
    bool finished_ = false;
};

/// The delays a GIF of `frames` frames at `fps` may have and still average
/// it: each within one hundredth of 100/fps (at least 2), the total within 2
/// hundredths of 100 frames / fps. Used to check ffmpeg's GIF.
bool delaysAverage(const GifInfo& info, double fps);

}  // namespace flypath
