#include "image/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "core/number_format.h"
#include "image/frame_sequence.h"
#include "image/text.h"

namespace flypath {

namespace {

constexpr int kMargin = 6;
constexpr int kLabelFontSize = 11;
constexpr Rgb kBackground{0.12f, 0.12f, 0.12f};
constexpr Rgb kLabelColour{0.95f, 0.95f, 0.95f};

}  // namespace

ContactSheet::ContactSheet(int frameCount, int frameWidth, int frameHeight,
                           const ContactSheetOptions& options)
    : options_(options), frameWidth_(frameWidth), frameHeight_(frameHeight) {
    if (frameCount < 1 || frameWidth < 1 || frameHeight < 1) {
        throw Error(ExitCode::BadInput, "a contact sheet needs at least one non-empty frame");
    }
    indices_ = evenlySpacedIndices(frameCount, std::max(1, options.maxThumbnails));
    const int n = thumbnailCount();
    columns_ = options.columns > 0
                   ? std::min(options.columns, n)
                   : std::min({n, 8, static_cast<int>(std::ceil(std::sqrt(double(n))))});
    rows_ = (n + columns_ - 1) / columns_;
    thumbWidth_ = std::clamp(options.thumbnailWidth, 1, frameWidth);
    thumbHeight_ =
        std::max(1, static_cast<int>(std::lround(double(thumbWidth_) * frameHeight / frameWidth)));
    // The strip is there with or without labels, so both layouts match.
    labelHeight_ = kLabelFontSize + 7;
    const int width = kMargin + columns_ * (thumbWidth_ + kMargin);
    const int height = kMargin + rows_ * (thumbHeight_ + labelHeight_ + kMargin);
    sheet_.reset(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8));
    OIIO::ImageBufAlgo::fill(sheet_, kBackground);
}

int ContactSheet::slotOf(int index) const {
    const auto it = std::lower_bound(indices_.begin(), indices_.end(), index);
    if (it == indices_.end() || *it != index)
        return -1;
    return static_cast<int>(it - indices_.begin());
}

SheetCell ContactSheet::cell(int slot) const {
    const int column = slot % columns_;
    const int row = slot / columns_;
    SheetCell c;
    c.x = kMargin + column * (thumbWidth_ + kMargin);
    c.y = kMargin + row * (thumbHeight_ + labelHeight_ + kMargin);
    c.labelX = c.x;
    c.labelY = c.y + thumbHeight_;
    return c;
}

void ContactSheet::add(int index, const OIIO::ImageBuf& frame, int frameNumber, double time) {
    const int slot = slotOf(index);
    if (slot < 0)
        return;
    const OIIO::ImageSpec& spec = frame.spec();
    if (spec.width != frameWidth_ || spec.height != frameHeight_) {
        throw Error(ExitCode::BadInput,
                    "frame " + std::to_string(frameNumber) + " is " + std::to_string(spec.width) +
                        "x" + std::to_string(spec.height) + ", the sequence is " +
                        std::to_string(frameWidth_) + "x" + std::to_string(frameHeight_));
    }
    const SheetCell c = cell(slot);
    OIIO::ImageBuf thumbnail;
    if (thumbWidth_ == frameWidth_ && thumbHeight_ == frameHeight_) {
        thumbnail.copy(frame);
    } else {
        thumbnail = OIIO::ImageBufAlgo::resize(
            frame, "", 0.0f, OIIO::ROI(0, thumbWidth_, 0, thumbHeight_, 0, 1, 0, spec.nchannels));
    }
    if (!OIIO::ImageBufAlgo::paste(sheet_, c.x, c.y, 0, 0, thumbnail,
                                   OIIO::ROI(0, thumbWidth_, 0, thumbHeight_, 0, 1, 0, 3))) {
        throw Error(ExitCode::IoError, "cannot place a thumbnail: " + sheet_.geterror());
    }
    if (options_.labels)
        labels_.push_back({slot, frameNumber, time});
    labelsDrawn_ = false;
}

std::string ContactSheet::label(int frameNumber, double time, LabelForm form) {
    switch (form) {
        case LabelForm::Full:
            return "frame " + std::to_string(frameNumber) + "  " + fixedNumber(time, 3) + " s";
        case LabelForm::Short:
            return std::to_string(frameNumber) + "  " + fixedNumber(time, 2) + " s";
        case LabelForm::Number:
            break;
    }
    return std::to_string(frameNumber);
}

ContactSheet::LabelForm ContactSheet::labelForm() const {
    // The longest form in which every label of the sheet fits its thumbnail:
    // one form for the whole sheet, so the labels read alike.
    for (const LabelForm form : {LabelForm::Full, LabelForm::Short}) {
        const bool fits = std::all_of(labels_.begin(), labels_.end(), [&](const Label& l) {
            return textExtent(label(l.frameNumber, l.time, form), kLabelFontSize)[0] <=
                   thumbWidth_ - 4;
        });
        if (fits)
            return form;
    }
    return LabelForm::Number;
}

const OIIO::ImageBuf& ContactSheet::image() const {
    if (!labelsDrawn_) {
        const LabelForm form = labelForm();
        for (const Label& l : labels_) {
            const SheetCell c = cell(l.slot);
            drawText(sheet_, c.labelX + 2, c.labelY + labelHeight_ - 5,
                     label(l.frameNumber, l.time, form), kLabelFontSize, kLabelColour,
                     OIIO::ImageBufAlgo::TextAlignX::Left, OIIO::ImageBufAlgo::TextAlignY::Baseline,
                     OIIO::ROI(c.labelX, c.labelX + thumbWidth_, c.labelY, c.labelY + labelHeight_,
                               0, 1, 0, 3));
        }
        labelsDrawn_ = true;
    }
    return sheet_;
}

void ContactSheet::write(const std::filesystem::path& file) const {
    writeImageAtomically(image(), file);
}

}  // namespace flypath
