#pragma once
/// A contact sheet: a grid of labelled thumbnails of a frame sequence, built
/// one frame at a time so that memory holds the sheet and one frame, never the
/// whole sequence.

#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "image/sequence_types.h"

namespace flypath {

/// The placement of one thumbnail on the sheet.
struct SheetCell {
    int x = 0, y = 0;            ///< top-left of the thumbnail
    int labelX = 0, labelY = 0;  ///< top-left of its label strip
};

class ContactSheet {
  public:
    /// A sheet for a sequence of `frameCount` frames of frameWidth x frameHeight.
    ContactSheet(int frameCount, int frameWidth, int frameHeight,
                 const ContactSheetOptions& options = {});

    /// The thumbnail slot of sequence position `index`, or -1 when that frame
    /// is not on the sheet.
    int slotOf(int index) const;
    /// Downscales `frame` into the slot of sequence position `index` and labels
    /// it with `frameNumber` and `time` (seconds). Frames not on the sheet are
    /// ignored.
    void add(int index, const OIIO::ImageBuf& frame, int frameNumber, double time);

    /// The sheet with its labels, all in one form: the longest that fits
    /// every label of the sheet (drawn once every frame is in).
    const OIIO::ImageBuf& image() const;
    /// Writes the sheet atomically (format from the extension).
    void write(const std::filesystem::path& file) const;

    int thumbnailCount() const { return static_cast<int>(indices_.size()); }
    int columns() const { return columns_; }
    int rows() const { return rows_; }
    int thumbnailWidth() const { return thumbWidth_; }
    int thumbnailHeight() const { return thumbHeight_; }
    int labelHeight() const { return labelHeight_; }
    SheetCell cell(int slot) const;

    /// A label's forms, longest first: "frame 12  0.500 s", "12  0.50 s", "12".
    enum class LabelForm { Full, Short, Number };
    static std::string label(int frameNumber, double time, LabelForm form = LabelForm::Full);
    /// The form this sheet's labels take.
    LabelForm labelForm() const;

  private:
    ContactSheetOptions options_;
    int frameWidth_, frameHeight_;
    std::vector<int> indices_;  ///< sequence positions on the sheet, increasing
    int columns_ = 1, rows_ = 1;
    int thumbWidth_ = 1, thumbHeight_ = 1, labelHeight_ = 0;
    struct Label {
        int slot = 0;
        int frameNumber = 0;
        double time = 0.0;
    };
    std::vector<Label> labels_;  ///< at most maxThumbnails
    // The labels are drawn on first use of the image, when all are known.
    mutable OIIO::ImageBuf sheet_;
    mutable bool labelsDrawn_ = false;
};

}  // namespace flypath
