#include "image/heatmap.h"

#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"

namespace flypath {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::ImageBuf differenceHeatmap(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, float gain) {
    if (a.spec().width != b.spec().width || a.spec().height != b.spec().height ||
        a.nchannels() != b.nchannels()) {
        throw Error(ExitCode::BadInput, "a heat map needs two images of the same size");
    }
    // Float throughout: the difference of two 8-bit images must not wrap.
    OIIO::ImageBuf fa, fb;
    fa.copy(a, OIIO::TypeDesc::FLOAT);
    fb.copy(b, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf difference = IBA::absdiff(fa, fb);
    OIIO::ImageBuf largest = IBA::maxchan(difference);
    OIIO::ImageBuf scaled = IBA::mul(largest, gain);
    OIIO::ImageBuf clamped = IBA::clamp(scaled, 0.0f, 1.0f);
    OIIO::ImageBuf coloured = IBA::color_map(clamped, 0, "inferno");
    if (coloured.has_error() || !coloured.initialized()) {
        throw Error(ExitCode::IoError, "cannot colour the heat map: " + coloured.geterror());
    }
    OIIO::ImageBuf result;
    result.copy(coloured, OIIO::TypeDesc::UINT8);
    return result;
}

OIIO::ImageBuf heatmapColourBar(int width, int height) {
    if (width < 2 || height < 1)
        throw Error(ExitCode::BadInput, "a colour bar needs at least 2x1 pixels");
    OIIO::ImageBuf ramp(OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::FLOAT));
    for (int x = 0; x < width; ++x) {
        const float value = static_cast<float>(x) / static_cast<float>(width - 1);
        IBA::fill(ramp, &value, OIIO::ROI(x, x + 1, 0, height, 0, 1, 0, 1));
    }
    OIIO::ImageBuf coloured = IBA::color_map(ramp, 0, "inferno");
    if (coloured.has_error() || !coloured.initialized()) {
        throw Error(ExitCode::IoError, "cannot colour the colour bar: " + coloured.geterror());
    }
    OIIO::ImageBuf result;
    result.copy(coloured, OIIO::TypeDesc::UINT8);
    return result;
}

}  // namespace flypath
