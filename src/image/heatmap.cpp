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

}  // namespace flypath
