#pragma once
/// The image stage's plain values that code outside libflypath_images sees:
/// the options and results passed through image_module/image_module.h. No
/// OpenImageIO type here, so flypath_core can include this header.

#include <optional>
#include <string>

namespace flypath {

/// The MP4's H.264 quality by default (`--crf`; libx264's own default).
inline constexpr int kDefaultCrf = 23;

/// How a contact sheet is laid out (image/contact_sheet.h).
struct ContactSheetOptions {
    /// Longer sequences are sampled evenly (first and last frame included).
    int maxThumbnails = 48;
    /// Thumbnail width in pixels (never wider than the frames); the height
    /// keeps the frames' aspect ratio.
    int thumbnailWidth = 160;
    /// Columns of the grid; 0 chooses about as many as rows (at most 8).
    int columns = 0;
    /// Draws "frame N  T s" in the strip under each thumbnail (the strip is
    /// there either way).
    bool labels = true;
};

/// What a GIF file holds, read back from disk (image/gif_writer.h).
struct GifInfo {
    int frameCount = 0;
    int width = 0, height = 0;
    int delayCentiseconds = -1;     ///< -1 when frames disagree or it is missing
    int minDelayCentiseconds = -1;  ///< the shortest frame delay; -1 when one is missing
    int maxDelayCentiseconds = -1;
    long long totalDelayCentiseconds = 0;  ///< one pass through the animation
    bool writtenByFfmpeg = false;          ///< palettegen/paletteuse, else OpenImageIO
    int loopCount = -1;                    ///< 0 loops forever; -1 when missing
};

/// What a SequenceAssembler wrote (image/sequence_assembler.h).
struct SequenceResult {
    int frames = 0;
    std::optional<GifInfo> gif;  ///< as read back and checked
    bool sheetWritten = false;
    bool mp4Written = false;
    bool ffmpegMissing = false;  ///< an MP4 was asked for but ffmpeg is not on PATH
    std::string mp4Error;        ///< ffmpeg's failure, when it failed
};

}  // namespace flypath
