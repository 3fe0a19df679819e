#include "image/frame_sequence.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/input_file.h"

namespace flypath {

namespace fs = std::filesystem;

std::string frameFileName(int frame) {
    return FrameNaming{}.stem(frame) + ".png";
}

std::vector<FrameRange> missingFrames(const std::vector<FrameFile>& frames) {
    std::vector<FrameRange> missing;
    for (std::size_t i = 1; i < frames.size(); ++i) {
        if (frames[i].number - frames[i - 1].number > 1)
            missing.push_back({frames[i - 1].number + 1, frames[i].number - 1});
    }
    return missing;
}

std::vector<int> evenlySpacedIndices(int total, int count) {
    std::vector<int> indices;
    if (total <= 0 || count <= 0)
        return indices;
    if (total <= count) {
        for (int i = 0; i < total; ++i)
            indices.push_back(i);
        return indices;
    }
    if (count == 1)
        return {0};
    for (int i = 0; i < count; ++i) {
        // Integer arithmetic so that the choice is exact and reproducible.
        const long long index =
            (static_cast<long long>(i) * (total - 1) + (count - 1) / 2) / (count - 1);
        indices.push_back(static_cast<int>(index));
    }
    return indices;
}

OIIO::ImageBuf readRgbImage(const fs::path& file) {
    // The colours as stored: an alpha channel is dropped, not multiplied in.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto input = OIIO::ImageInput::open(file.string(), &config);
    if (!input) {
        throw Error(ExitCode::IoError,
                    "cannot read image " + file.string() + ": " + OIIO::geterror());
    }
    const OIIO::ImageSpec& spec = input->spec();
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1) {
        throw Error(ExitCode::IoError, "empty image: " + file.string());
    }
    OIIO::ImageBuf rgb(OIIO::ImageSpec(spec.width, spec.height, 3, OIIO::TypeDesc::UINT8));
    auto* pixels = static_cast<unsigned char*>(rgb.localpixels());
    bool ok = false;
    if (spec.nchannels >= 3) {
        ok = input->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels);
    } else {
        // Grey (or grey + alpha): read the grey channel into the red slot of
        // each pixel, then copy it to green and blue.
        const OIIO::stride_t pixelStride = 3;
        ok = input->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, pixels, pixelStride);
        if (ok) {
            const std::size_t n = static_cast<std::size_t>(spec.width) * spec.height;
            for (std::size_t i = 0; i < n; ++i)
                pixels[3 * i + 1] = pixels[3 * i + 2] = pixels[3 * i];
        }
    }
    if (!ok) {
        throw Error(ExitCode::IoError,
                    "cannot read image " + file.string() + ": " + input->geterror());
    }
    return rgb;
}

namespace {

/// imageReadsBack for a PNG; any other format opens at the right size.
bool readsBackWhole(const fs::path& file, int width, int height) {
    if (file.extension() == ".png")
        return imageReadsBack(file, width, height);
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        (void)OIIO::geterror();
        return false;
    }
    return in->spec().width == width && in->spec().height == height;
}

}  // namespace

fs::path temporarySibling(const fs::path& file) {
    // Hidden, so that nothing listing the folder takes it for an output.
    return file.parent_path() / ("." + temporaryFileKeepingExtension(file.filename()).string());
}

void writeImageAtomically(const OIIO::ImageBuf& image, const fs::path& file) {
    const fs::path temporary = temporarySibling(file);
    const std::string format =
        file.extension().string().empty() ? std::string() : file.extension().string().substr(1);
    if (!image.write(temporary.string(), OIIO::TypeUnknown, format)) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file.string() + ": " + image.geterror());
    }
    // A writer may not notice a full disk: the file replaces the old one only
    // once it is on disk and reads back whole.
    try {
        syncFile(temporary);
    } catch (const Error& e) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file.string() + ": " + e.what());
    }
    if (!readsBackWhole(temporary, image.spec().width, image.spec().height)) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file.string() +
                                           ": it did not read back whole (a full disk?); the "
                                           "old file is kept");
    }
    std::error_code ec;
    fs::rename(temporary, file, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError, "cannot write " + file.string() + ": " + ec.message());
    }
}

void writeTextAtomically(const fs::path& file, const std::string& text) {
    const fs::path temporary = temporarySibling(file);
    bool written = false;
    {
        std::ofstream out(temporary, std::ios::binary);
        out << text;
        written = static_cast<bool>(out.flush());
    }
    std::error_code ec;
    if (written)
        fs::rename(temporary, file, ec);
    if (!written || ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(ExitCode::IoError,
                    "cannot write " + file.string() + (ec ? ": " + ec.message() : std::string()));
    }
}

namespace {

/// A complete PNG ends with its IEND chunk. Checking that first keeps a
/// truncated frame away from libpng, whose error path prints to stderr and
/// (through OpenImageIO's reader) leaks.
bool hasPngTrailer(const fs::path& file) {
    static const unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
    FileProblem problem;  // a FIFO or device in frames/ is no frame, and is not waited on
    std::uintmax_t size = 0;
    const UniqueFd fd = openRegularFile(file, problem, &size);
    unsigned char tail[12] = {};
    if (!fd.valid() || size < sizeof tail ||
        ::pread(fd.get(), tail, sizeof tail, static_cast<off_t>(size - sizeof tail)) !=
            static_cast<ssize_t>(sizeof tail))
        return false;
    return std::equal(std::begin(tail), std::end(tail), std::begin(kIend));
}

}  // namespace

bool imageReadsBack(const fs::path& file, int width, int height) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec) || !hasPngTrailer(file))
        return false;
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        (void)OIIO::geterror();  // consume the message: a missing frame is no error here
        return false;
    }
    const OIIO::ImageSpec spec = in->spec();
    bool ok = spec.width == width && spec.height == height && spec.nchannels > 0;
    if (ok) {
        std::vector<unsigned char> pixels(static_cast<size_t>(spec.width) * spec.height *
                                          spec.nchannels);
        ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
        if (!ok)
            (void)in->geterror();
    }
    in->close();
    return ok;
}

}  // namespace flypath
