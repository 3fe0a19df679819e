#include "golden_support.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace flypath::test {

namespace fs = std::filesystem;

namespace {

// Reads a whole image into memory as float pixels, or says why it cannot.
bool readImage(const fs::path& file, OIIO::ImageBuf& image, std::string& problem) {
    image.reset(file.string());
    if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        problem = "cannot read " + file.string() + ": " + image.geterror();
        return false;
    }
    return true;
}

std::string percent(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g%%", value);
    return buffer;
}

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
    return buffer;
}

const char* verdictName(Verdict verdict) {
    switch (verdict) {
        case Verdict::Pass:
            return "PASS";
        case Verdict::Warn:
            return "WARN";
        case Verdict::Fail:
            return "FAIL";
        case Verdict::Mismatch:
            break;
    }
    return "MISMATCH";
}

}  // namespace

std::string ImageComparison::describe(const ImageThresholds& thresholds) const {
    if (verdict == Verdict::Mismatch)
        return std::string("MISMATCH: ") + problem;
    return std::string(verdictName(verdict)) + ": " + percent(failPercent) + " of pixels over " +
           number(thresholds.fail) + " (allowed " + percent(thresholds.failPercent) + "), " +
           percent(warnPercent) + " over " + number(thresholds.warn) + ", max " + number(maxError) +
           " at (" + std::to_string(maxX) + ", " + std::to_string(maxY) + "), RMS " +
           number(rmsError);
}

ImageComparison compareImages(const fs::path& actual, const fs::path& expected,
                              const ImageThresholds& thresholds) {
    ImageComparison result;
    OIIO::ImageBuf a;
    OIIO::ImageBuf b;
    if (!readImage(actual, a, result.problem) || !readImage(expected, b, result.problem))
        return result;
    const OIIO::ImageSpec& sa = a.spec();
    const OIIO::ImageSpec& sb = b.spec();
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        result.problem = "size or channels differ: " + std::to_string(sa.width) + "x" +
                         std::to_string(sa.height) + "x" + std::to_string(sa.nchannels) +
                         " against " + std::to_string(sb.width) + "x" + std::to_string(sb.height) +
                         "x" + std::to_string(sb.nchannels);
        return result;
    }
    const OIIO::ImageBufAlgo::CompareResults cr =
        OIIO::ImageBufAlgo::compare(a, b, thresholds.fail, thresholds.warn);
    // CompareResults::error only says that some pixel failed (OIIO 2.4); a
    // real problem shows as an error on the buffers.
    if (a.has_error() || b.has_error()) {
        result.problem = "compare failed: " + a.geterror() + b.geterror();
        return result;
    }
    const double pixels = static_cast<double>(sa.image_pixels());
    result.failPercent = 100.0 * static_cast<double>(cr.nfail) / pixels;
    result.warnPercent = 100.0 * static_cast<double>(cr.nwarn) / pixels;
    result.meanError = cr.meanerror;
    result.rmsError = cr.rms_error;
    result.maxError = cr.maxerror;
    result.maxX = cr.maxx;
    result.maxY = cr.maxy;
    // idiff: more failing pixels than allowed is FAIL; else more warning
    // pixels than allowed is WARN.
    if (result.failPercent > thresholds.failPercent)
        result.verdict = Verdict::Fail;
    else if (result.warnPercent > thresholds.warnPercent)
        result.verdict = Verdict::Warn;
    else
        result.verdict = Verdict::Pass;
    return result;
}

bool identicalPixels(const fs::path& a, const fs::path& b) {
    ImageThresholds exact;  // every threshold 0: any difference at all fails
    const ImageComparison c = compareImages(a, b, exact);
    return c.verdict == Verdict::Pass && c.maxError == 0.0;
}

FailureImages writeFailureImages(const fs::path& actual, const fs::path& expected,
                                 const fs::path& dir, const std::string& name) {
    fs::create_directories(dir);
    FailureImages files{dir / (name + ".actual.png"), dir / (name + ".diff.png")};
    try {
        writeReferencePng(actual, files.actual);
    } catch (const std::exception&) {
        files.actual.clear();  // unreadable: nothing to copy
    }
    OIIO::ImageBuf a;
    OIIO::ImageBuf b;
    std::string problem;
    if (!readImage(actual, a, problem) || !readImage(expected, b, problem) ||
        a.spec().width != b.spec().width || a.spec().height != b.spec().height ||
        a.spec().nchannels != b.spec().nchannels) {
        files.difference.clear();  // nothing to subtract
        return files;
    }
    // As `idiff -abs -scale 4 -od`: small differences become visible.
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
    diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
    diff = OIIO::ImageBufAlgo::clamp(diff, 0.0f, 1.0f);
    if (!diff.write(files.difference.string(), OIIO::TypeDesc::UINT8))
        files.difference.clear();
    return files;
}

void writeReferencePng(const fs::path& image, const fs::path& target) {
    OIIO::ImageBuf source;
    std::string problem;
    if (!readImage(image, source, problem))
        throw std::runtime_error(problem);
    const OIIO::ImageSpec& s = source.spec();
    OIIO::ImageSpec spec(s.width, s.height, s.nchannels, OIIO::TypeDesc::UINT8);
    spec.attribute("png:compressionLevel", 9);
    std::vector<unsigned char> pixels(s.image_pixels() * static_cast<size_t>(s.nchannels));
    if (!source.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, pixels.data()))
        throw std::runtime_error("cannot read the pixels of " + image.string());

    fs::create_directories(target.parent_path());
    const fs::path temporary = target.string() + ".tmp.png";
    auto out = OIIO::ImageOutput::create(temporary.string());
    if (!out || !out->open(temporary.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close()) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + temporary.string() + ": " + OIIO::geterror());
    }
    fs::rename(temporary, target);
}

bool updateGoldenRequested() {
    const char* value = std::getenv("FLYPATH_UPDATE_GOLDEN");
    return value != nullptr && std::string(value) == "1";
}

}  // namespace flypath::test
