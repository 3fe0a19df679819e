#include "image/text.h"

#include <string>

#include "core/error.h"

namespace flypath {

namespace IBA = OIIO::ImageBufAlgo;

void drawText(OIIO::ImageBuf& image, int x, int y, std::string_view text, int fontSize,
              const Rgb& colour, IBA::TextAlignX alignX, IBA::TextAlignY alignY, OIIO::ROI clip) {
    if (text.empty())
        return;
    auto fail = [](const OIIO::ImageBuf& where) {
        return Error(ExitCode::IoError, "cannot draw text with font " + std::string(kLabelFont) +
                                            " (install fonts-dejavu-core): " + where.geterror());
    };
    if (!clip.defined()) {
        if (!IBA::render_text(image, x, y, text, fontSize, kLabelFont, colour, alignX, alignY)) {
            throw fail(image);
        }
        return;
    }
    // render_text does not clip to its ROI in OpenImageIO 2.4: draw into a
    // copy of the region and paste that back.
    clip = OIIO::roi_intersection(clip, image.roi());
    if (clip.width() <= 0 || clip.height() <= 0)
        return;
    OIIO::ImageBuf region = IBA::cut(image, clip);
    if (!IBA::render_text(region, x - clip.xbegin, y - clip.ybegin, text, fontSize, kLabelFont,
                          colour, alignX, alignY)) {
        throw fail(region);
    }
    if (!IBA::paste(image, clip.xbegin, clip.ybegin, 0, 0, region))
        throw fail(image);
}

std::array<int, 2> textExtent(std::string_view text, int fontSize) {
    // OpenImageIO measures "" as the empty box [INT_MAX, INT_MIN), whose
    // width() overflows: nothing to draw takes no room.
    if (text.empty())
        return {0, 0};
    const OIIO::ROI roi = IBA::text_size(text, fontSize, kLabelFont);
    if (!roi.defined()) {
        throw Error(ExitCode::IoError, "cannot measure text with font " + std::string(kLabelFont) +
                                           " (install fonts-dejavu-core)");
    }
    return {roi.width(), roi.height()};
}

void fillRect(OIIO::ImageBuf& image, int x0, int y0, int x1, int y1, const Rgb& colour) {
    const OIIO::ROI roi =
        OIIO::roi_intersection(OIIO::ROI(x0, x1, y0, y1, 0, 1, 0, 3), image.roi());
    if (roi.width() <= 0 || roi.height() <= 0)
        return;
    IBA::fill(image, colour, roi);
}

}  // namespace flypath
