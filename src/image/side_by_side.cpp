#include "image/side_by_side.h"

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "image/text.h"

namespace flypath {

namespace IBA = OIIO::ImageBufAlgo;

namespace {
constexpr int kFontSize = 12;
constexpr Rgb kStrip{0.1f, 0.1f, 0.1f};
constexpr Rgb kText{1.0f, 1.0f, 1.0f};
constexpr Rgb kCaption{0.8f, 0.8f, 0.8f};
}  // namespace

OIIO::ImageBuf composeSideBySide(const std::vector<Panel>& panels, const std::string& caption) {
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
    OIIO::ImageBuf frame(
        OIIO::ImageSpec(width, height + kPanelLabelHeight, 3, OIIO::TypeDesc::UINT8));
    IBA::fill(frame, kStrip);
    const int baseline = kPanelLabelHeight - 5;
    int x = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Panel& p = panels[i];
        const int w = p.image->spec().width;
        if (!IBA::paste(frame, x, kPanelLabelHeight, 0, 0, *p.image)) {
            throw Error(ExitCode::IoError, "cannot compose panels: " + frame.geterror());
        }
        const OIIO::ROI strip(x, x + w, 0, kPanelLabelHeight, 0, 1, 0, 3);
        drawText(frame, x + 4, baseline, p.label, kFontSize, kText, IBA::TextAlignX::Left,
                 IBA::TextAlignY::Baseline, strip);
        // The caption only where it fits beside the label.
        if (i + 1 == panels.size() && !caption.empty() &&
            textExtent(p.label, kFontSize)[0] + textExtent(caption, kFontSize)[0] + 16 <= w) {
            drawText(frame, x + w - 4, baseline, caption, kFontSize, kCaption,
                     IBA::TextAlignX::Right, IBA::TextAlignY::Baseline, strip);
        }
        x += w + kPanelGap;
    }
    return frame;
}

}  // namespace flypath
