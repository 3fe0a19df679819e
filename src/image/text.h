#pragma once
/// Text drawing for every image flypath labels. OpenImageIO's default font
/// cannot be found on Debian ("Could not set default font face"), so every
/// call names DejaVu Sans (package fonts-dejavu-core).

#include <array>
#include <string_view>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace flypath {

using Rgb = std::array<float, 3>;

/// The font every label uses.
constexpr const char* kLabelFont = "DejaVuSans";

/// Draws `text` into `image` (RGB) with the given alignment, clipped to `clip`
/// when it is defined. Throws
/// Error(IoError) when the font cannot be loaded, so that a sheet is never
/// silently written without its labels.
void drawText(OIIO::ImageBuf& image, int x, int y, std::string_view text, int fontSize,
              const Rgb& colour,
              OIIO::ImageBufAlgo::TextAlignX alignX = OIIO::ImageBufAlgo::TextAlignX::Left,
              OIIO::ImageBufAlgo::TextAlignY alignY = OIIO::ImageBufAlgo::TextAlignY::Baseline,
              OIIO::ROI clip = {});

/// Width and height in pixels of `text` at `fontSize`.
std::array<int, 2> textExtent(std::string_view text, int fontSize);

/// Fills the rectangle [x0, x1) x [y0, y1) of `image` (clipped) with `colour`.
void fillRect(OIIO::ImageBuf& image, int x0, int y0, int x1, int y1, const Rgb& colour);

}  // namespace flypath
