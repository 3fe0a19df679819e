#pragma once
/// Difference heat maps: where two renders of the same frame differ.

#include <OpenImageIO/imagebuf.h>

namespace flypath {

/// Per pixel the largest channel difference |a - b| (0..1), multiplied by
/// `gain` and clamped, through OpenImageIO's perceptually uniform "inferno"
/// colour map: black where the images agree, through purple and orange to
/// pale yellow where they differ by 1/gain of the full range or more.
/// Returns 8-bit RGB of a's size; a and b must have the same size.
OIIO::ImageBuf differenceHeatmap(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                                 float gain = 2.0f);

/// The heat map's scale as a horizontal bar of `width` x `height` pixels:
/// left black (no difference), right the colour of a difference of 1/gain
/// or more, through the same "inferno" map. 8-bit RGB.
OIIO::ImageBuf heatmapColourBar(int width, int height);

}  // namespace flypath
