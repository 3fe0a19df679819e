#pragma once
/// Side-by-side comparison frames: panels left to right, each under a label
/// strip.

#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>

namespace flypath {

struct Panel {
    const OIIO::ImageBuf* image = nullptr;  ///< 8-bit RGB; all panels the same height
    std::string label;                      ///< drawn in the strip above the panel
};

/// Height of the label strip above each panel, in pixels.
constexpr int kPanelLabelHeight = 18;
/// Gap between panels, in pixels.
constexpr int kPanelGap = 2;

/// Panels left to right with labels above them; `caption` (e.g. the frame
/// and time) is drawn right-aligned in the last panel's strip when it fits
/// beside that panel's label.
OIIO::ImageBuf composeSideBySide(const std::vector<Panel>& panels, const std::string& caption = {});

}  // namespace flypath
