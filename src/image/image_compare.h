#pragma once
/// Per-frame image differences between interpolation modes.

#include <OpenImageIO/imagebuf.h>

namespace flypath {

/// How much two same-sized images differ; channel values in [0, 1].
struct ImageDifference {
    double meanError = 0.0;          ///< mean absolute difference over pixels and channels
    double maxError = 0.0;           ///< largest absolute channel difference
    double fractionDiffering = 0.0;  ///< pixels with any channel off by more than the threshold
};

/// Compares a and b (same size and channels) with OpenImageIO's
/// ImageBufAlgo::compare. Throws Error(BadInput) when the sizes differ.
ImageDifference compareImages(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b,
                              float threshold = 1.0f / 255.0f);

}  // namespace flypath
