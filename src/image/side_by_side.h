#pragma once
/// Side-by-side comparison frames: panels left to right, each under a caption
/// strip of two lines (the mode and its deviation from the reference, or a
/// heat map's name and its colour bar), and a strip under them all with the
/// frame number and time. The strips have a fixed height; the font shrinks
/// (down to kMinCaptionFont) where a line would not fit its panel, so that at
/// 160 pixels per panel every caption is whole and legible.

#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

namespace flypath {

struct Panel {
    const OIIO::ImageBuf* image = nullptr;  ///< 8-bit RGB; all panels the same height
    std::string label;                      ///< line 1: the mode, or "|euler - squad|"
    std::string detail;                     ///< line 2 (a frame panel): "30.00 deg from squad"
    /// A heat map's line 2 instead: its colour bar (heatmapColourBar), from 0
    /// to this difference, where the map saturates, labelled at both ends.
    std::optional<double> colourBarTop;
};

/// Caption font sizes in pixels: the largest used, and the smallest a line
/// shrinks to before it is clipped.
constexpr int kCaptionFontSize = 12;
constexpr int kMinCaptionFont = 8;
/// Height of one caption line.
constexpr int kCaptionLineHeight = kCaptionFontSize + 5;
/// Height of the strip above each panel (two lines) and of the strip under
/// all panels (the frame and time).
constexpr int kPanelLabelHeight = 2 * kCaptionLineHeight + 4;
constexpr int kFrameCaptionHeight = kCaptionLineHeight + 4;
/// Gap between panels, in pixels.
constexpr int kPanelGap = 2;

/// Where the captions went, for tests.
struct SideBySideLayout {
    std::vector<OIIO::ROI> panels;      ///< each panel's image
    std::vector<int> labelFont;         ///< font size of each panel's line 1
    std::vector<int> detailFont;        ///< font size of each panel's line 2 (0: none)
    std::vector<int> labelWidth;        ///< text width of each panel's line 1
    std::vector<int> detailWidth;       ///< text width of each panel's line 2
    std::vector<OIIO::ROI> colourBars;  ///< each panel's colour bar (undefined: none)
    OIIO::ROI caption;                  ///< the strip under the panels
    int captionFont = 0;
};

/// Panels left to right under their captions, `caption` (the frame and time)
/// in the strip under them.
OIIO::ImageBuf composeSideBySide(const std::vector<Panel>& panels, const std::string& caption = {},
                                 SideBySideLayout* layout = nullptr);

}  // namespace flypath
