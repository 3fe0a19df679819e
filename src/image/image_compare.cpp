#include "image/image_compare.h"

#include <string>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"

namespace flypath {

ImageDifference compareImages(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, float threshold) {
    const OIIO::ImageSpec& sa = a.spec();
    const OIIO::ImageSpec& sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        throw Error(ExitCode::BadInput, "cannot compare a " + std::to_string(sa.width) + "x" +
                                            std::to_string(sa.height) + " image with a " +
                                            std::to_string(sb.width) + "x" +
                                            std::to_string(sb.height) + " one");
    }
    const auto result = OIIO::ImageBufAlgo::compare(a, b, threshold, threshold);
    // OpenImageIO 2.4 also sets result.error when pixels exceed the fail
    // threshold, so only an error message on the images means failure.
    if (a.has_error() || b.has_error()) {
        throw Error(ExitCode::IoError, "image comparison failed: " + a.geterror() + b.geterror());
    }
    ImageDifference d;
    d.meanError = result.meanerror;
    d.maxError = result.maxerror;
    const double pixels = static_cast<double>(sa.width) * sa.height;
    d.fractionDiffering = pixels > 0 ? static_cast<double>(result.nfail) / pixels : 0.0;
    return d;
}

}  // namespace flypath
