#pragma once
/// Turns a stream of frames into the sequence outputs (animated GIF, MP4,
/// contact sheet) in one pass: each frame is decoded once, handed to every
/// writer, and released. Memory holds one frame, the sheet and the writers'
/// buffers, whatever the number of frames.

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "image/contact_sheet.h"
#include "image/frame_sequence.h"
#include "image/gif_writer.h"

namespace flypath {

class VideoWriter;

/// Which outputs to write, and the timing of the frames.
struct SequenceOutputs {
    double fps = 24.0;
    double startTime = 0.0;  ///< time of frame 0, for the sheet's labels
    std::optional<std::filesystem::path> gif;
    std::optional<std::filesystem::path> sheet;
    std::optional<std::filesystem::path> mp4;
    ContactSheetOptions sheetOptions;
};

class SequenceAssembler {
  public:
    /// `frameCount` frames will be added (the sheet samples them evenly).
    /// Warnings (no ffmpeg) go to `warnings`.
    SequenceAssembler(SequenceOutputs outputs, int frameCount, std::ostream& warnings);
    ~SequenceAssembler();

    /// Adds the next frame (8-bit RGB; every frame the size of the first).
    void add(const OIIO::ImageBuf& frame, int frameNumber);
    /// Finishes every output (GIF read back and checked). A failing ffmpeg is
    /// reported in the result, not thrown, so that the other outputs stand.
    SequenceResult finish();

  private:
    void open(int width, int height);

    SequenceOutputs outputs_;
    int frameCount_;
    std::ostream& warnings_;
    int added_ = 0;
    std::unique_ptr<GifWriter> gif_;
    std::unique_ptr<ContactSheet> sheet_;
    std::unique_ptr<VideoWriter> video_;
    SequenceResult result_;
};

/// Reads `frames` in order, one at a time, into a SequenceAssembler. Frame
/// times are startTime + number / fps.
SequenceResult assembleFrames(const std::vector<FrameFile>& frames, const SequenceOutputs& outputs,
                              std::ostream& warnings);

}  // namespace flypath
