#pragma once
/// Turns a stream of frames into the sequence outputs (animated GIF, MP4,
/// contact sheet) in one pass: each frame is decoded once, handed to every
/// writer, and released. Memory holds one frame, the sheet and the writers'
/// buffers, whatever the number of frames.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "image/contact_sheet.h"
#include "image/frame_sequence.h"
#include "image/gif_writer.h"
#include "image/video_writer.h"

namespace flypath {

/// Which outputs to write, and the timing of the frames.
struct SequenceOutputs {
    double fps = 24.0;       ///< the rate the GIF and MP4 play at
    double startTime = 0.0;  ///< time of frame 0, for the sheet's labels
    /// Frame numbers to times for the sheet's labels: startTime + number /
    /// labelFps (unset: fps). A stride selection plays at fps / stride, while
    /// its frames keep the path's times.
    std::optional<double> labelFps;
    std::optional<std::filesystem::path> gif;
    std::optional<std::filesystem::path> sheet;
    std::optional<std::filesystem::path> mp4;
    ContactSheetOptions sheetOptions;
    int crf = kDefaultCrf;  ///< the MP4's H.264 quality (ffmpeg -crf)
    /// The GIF through ffmpeg (FfmpegGifWriter) when it is installed and the
    /// rate is at most kFfmpegGifMaxFps; else OpenImageIO's writer.
    bool gifWithFfmpeg = true;
    /// Told each step after the frames are in ("MP4", "contact sheet", "GIF").
    std::function<void(const std::string&)> onStep;
    /// Asked while ffmpeg runs; true stops it (Error(Interrupted)).
    std::function<bool()> interrupted;
};

class SequenceAssembler {
  public:
    /// `frameCount` frames will be added (the sheet samples them evenly).
    /// Warnings (no ffmpeg) go to `warnings`.
    SequenceAssembler(SequenceOutputs outputs, int frameCount, std::ostream& warnings);
    ~SequenceAssembler();

    /// Adds the next frame (8-bit RGB; every frame the size of the first),
    /// read from `file` (which ffmpeg's GIF reads again; without a file the
    /// GIF is OpenImageIO's).
    void add(const OIIO::ImageBuf& frame, int frameNumber, const std::filesystem::path& file = {});
    /// Finishes every output (GIF read back and checked). A failing ffmpeg is
    /// reported in the result, not thrown, so that the other outputs stand;
    /// a failing sheet or GIF is thrown (Error(IoError), all failures in one
    /// message) once every output has been tried.
    SequenceResult finish();

  private:
    void open(int width, int height, bool haveFile);
    void step(const std::string& what) const;

    SequenceOutputs outputs_;
    int frameCount_;
    std::ostream& warnings_;
    int added_ = 0;
    int width_ = 0, height_ = 0;
    std::unique_ptr<GifWriter> gif_;
    std::unique_ptr<FfmpegGifWriter> ffmpegGif_;
    std::unique_ptr<ContactSheet> sheet_;
    std::unique_ptr<VideoWriter> video_;
    SequenceResult result_;
};

/// Reads `frames` in order, one at a time, into a SequenceAssembler. Frame
/// times are startTime + number / fps.
SequenceResult assembleFrames(const std::vector<FrameFile>& frames, const SequenceOutputs& outputs,
                              std::ostream& warnings);

}  // namespace flypath
