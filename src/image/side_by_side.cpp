#include "image/side_by_side.h"

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "core/number_format.h"
#include "image/heatmap.h"
#include "image/text.h"

namespace flypath {

namespace IBA = OIIO::ImageBufAlgo;

namespace {

constexpr Rgb kStrip{0.1f, 0.1f, 0.1f};
constexpr Rgb kText{1.0f, 1.0f, 1.0f};
constexpr Rgb kDetail{0.85f, 0.85f, 0.85f};
constexpr int kMargin = 4;

/// The largest font from kCaptionFontSize down to kMinCaptionFont at which
/// `text` is at most `width` pixels wide (the smallest when none is).
int fittingFont(const std::string& text, int width) {
    int size = kCaptionFontSize;
    while (size > kMinCaptionFont && textExtent(text, size)[0] > width)
        --size;
    return size;
}

std::string scaleLabel(double value) {
    return shortNumber(value, 6);  // "%g"
}

}  // namespace

OIIO::ImageBuf composeSideBySide(const std::vector<Panel>& panels, const std::string& caption,
                                 SideBySideLayout* layout) {
    if (panels.empty())
        throw Error(ExitCode::BadInput, "side by side needs at least one panel");
    const int height = panels.front().image->spec().height;
    int width = 0;
    for (const Panel& p : panels) {
        if (!p.image || p.image->spec().height != height || p.image->nchannels() != 3) {
            throw Error(ExitCode::BadInput, "side-by-side panels must be RGB of the same height");
        }
        width += p.image->spec().width;
    }
    width += kPanelGap * static_cast<int>(panels.size() - 1);
    const int total = kPanelLabelHeight + height + kFrameCaptionHeight;
    OIIO::ImageBuf frame(OIIO::ImageSpec(width, total, 3, OIIO::TypeDesc::UINT8));
    IBA::fill(frame, kStrip);
    SideBySideLayout placed;
    const int line1 = kCaptionLineHeight - 3;
    const int line2 = 2 * kCaptionLineHeight - 1;
    int x = 0;
    for (const Panel& p : panels) {
        const int w = p.image->spec().width;
        if (!IBA::paste(frame, x, kPanelLabelHeight, 0, 0, *p.image)) {
            throw Error(ExitCode::IoError, "cannot compose panels: " + frame.geterror());
        }
        placed.panels.emplace_back(x, x + w, kPanelLabelHeight, kPanelLabelHeight + height, 0, 1, 0,
                                   3);
        const OIIO::ROI strip(x, x + w, 0, kPanelLabelHeight, 0, 1, 0, 3);
        const int room = w - 2 * kMargin;
        const int labelFont = fittingFont(p.label, room);
        drawText(frame, x + kMargin, line1, p.label, labelFont, kText, IBA::TextAlignX::Left,
                 IBA::TextAlignY::Baseline, strip);
        placed.labelFont.push_back(labelFont);
        placed.labelWidth.push_back(p.label.empty() ? 0 : textExtent(p.label, labelFont)[0]);
        if (p.colourBarTop) {
            // "0 [inferno gradient] 0.5": the bar is the heat map's own colours.
            const std::string low = "0", high = scaleLabel(*p.colourBarTop) + "+";
            const int font = fittingFont(low + " " + high + " ", room / 2);
            const int lowWidth = textExtent(low, font)[0], highWidth = textExtent(high, font)[0];
            const int barX0 = x + kMargin + lowWidth + 4;
            const int barX1 = x + w - kMargin - highWidth - 4;
            const int barY0 = kCaptionLineHeight + 2;
            const int barY1 = 2 * kCaptionLineHeight;
            drawText(frame, x + kMargin, line2, low, font, kDetail, IBA::TextAlignX::Left,
                     IBA::TextAlignY::Baseline, strip);
            drawText(frame, x + w - kMargin, line2, high, font, kDetail, IBA::TextAlignX::Right,
                     IBA::TextAlignY::Baseline, strip);
            OIIO::ROI bar;
            if (barX1 - barX0 >= 8) {
                const OIIO::ImageBuf gradient = heatmapColourBar(barX1 - barX0, barY1 - barY0);
                IBA::paste(frame, barX0, barY0, 0, 0, gradient);
                bar = OIIO::ROI(barX0, barX1, barY0, barY1, 0, 1, 0, 3);
            }
            placed.detailFont.push_back(font);
            placed.detailWidth.push_back(barX1 - barX0 + lowWidth + highWidth + 8);
            placed.colourBars.push_back(bar);
        } else {
            const int detailFont = p.detail.empty() ? 0 : fittingFont(p.detail, room);
            if (!p.detail.empty()) {
                drawText(frame, x + kMargin, line2, p.detail, detailFont, kDetail,
                         IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, strip);
            }
            placed.detailFont.push_back(detailFont);
            placed.detailWidth.push_back(p.detail.empty() ? 0
                                                          : textExtent(p.detail, detailFont)[0]);
            placed.colourBars.emplace_back();
        }
        x += w + kPanelGap;
    }
    placed.caption = OIIO::ROI(0, width, kPanelLabelHeight + height, total, 0, 1, 0, 3);
    if (!caption.empty()) {
        placed.captionFont = fittingFont(caption, width - 2 * kMargin);
        drawText(frame, kMargin, total - 6, caption, placed.captionFont, kText,
                 IBA::TextAlignX::Left, IBA::TextAlignY::Baseline, placed.caption);
    }
    if (layout)
        *layout = std::move(placed);
    return frame;
}

}  // namespace flypath
