// The runner's frame check without OpenImageIO (render/png_check.h): whole
// PNGs pass; truncated, CRC-corrupted, trailing and wrong-size ones fail.
#include <cstdint>
#include <string>
#include <vector>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "render/png_check.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (const unsigned char byte : bytes) {
        crc ^= byte;
        for (int bit = 0; bit < 8; ++bit)
            crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string bigEndian(std::uint32_t value) {
    return {static_cast<char>(value >> 24), static_cast<char>(value >> 16),
            static_cast<char>(value >> 8), static_cast<char>(value)};
}

/// A PNG chunk with a correct CRC (or `crcDelta` added to it).
std::string pngChunk(const std::string& type, const std::string& data, std::uint32_t crcDelta = 0) {
    return bigEndian(static_cast<std::uint32_t>(data.size())) + type + data +
           bigEndian(crc32(type + data) + crcDelta);
}

struct Chunk {
    size_t offset;  ///< of its length field
    std::string type;
    size_t length;
};

std::vector<Chunk> chunksOf(const std::string& png) {
    std::vector<Chunk> chunks;
    for (size_t at = 8; at + 12 <= png.size();) {
        const auto byte = [&](size_t i) { return static_cast<unsigned char>(png[i]); };
        const size_t length = (size_t{byte(at)} << 24) | (size_t{byte(at + 1)} << 16) |
                              (size_t{byte(at + 2)} << 8) | byte(at + 3);
        chunks.push_back({at, png.substr(at + 4, 4), length});
        at += 12 + length;
    }
    return chunks;
}

const Chunk& chunkOfType(const std::vector<Chunk>& chunks, const std::string& type) {
    for (const Chunk& chunk : chunks) {
        if (chunk.type == type)
            return chunk;
    }
    FAIL("no " << type << " chunk");
    return chunks.front();
}

/// A 64x48 gradient written by OpenImageIO (as povray would write a frame).
std::string validPng(const fs::path& dir) {
    const fs::path file = dir / "valid.png";
    OIIO::ImageBuf image(OIIO::ImageSpec(64, 48, 3, OIIO::TypeDesc::UINT8));
    const float top[3] = {0.1f, 0.5f, 0.9f};
    const float bottom[3] = {0.9f, 0.2f, 0.1f};
    OIIO::ImageBufAlgo::fill(image, top, top, bottom, bottom);
    REQUIRE(image.write(file.string()));
    return readWholeFile(file);
}

bool check(const fs::path& dir, const std::string& bytes, int width = 64, int height = 48) {
    const fs::path file = dir / "candidate.png";
    writeFileAtomically(file, bytes);
    return pngIsWhole(file, width, height);
}

}  // namespace

TEST_CASE("a whole PNG of the right size passes the frame check", "[render][png]") {
    const fs::path dir = test::freshOutputDir("png_check_whole");
    const std::string png = validPng(dir);
    CHECK(check(dir, png));
    INFO("an ancillary chunk with a correct CRC is fine");
    const std::vector<Chunk> chunks = chunksOf(png);  // iend refers into it
    const Chunk& iend = chunkOfType(chunks, "IEND");
    CHECK(check(dir, png.substr(0, iend.offset) + pngChunk("tEXt", std::string("a\0b", 3)) +
                         png.substr(iend.offset)));
}

TEST_CASE("a PNG of another size fails the frame check", "[render][png]") {
    const fs::path dir = test::freshOutputDir("png_check_size");
    const std::string png = validPng(dir);
    CHECK_FALSE(check(dir, png, 64, 49));
    CHECK_FALSE(check(dir, png, 63, 48));
    CHECK_FALSE(check(dir, png, 48, 64));
}

TEST_CASE("a truncated PNG fails the frame check at every length", "[render][png]") {
    const fs::path dir = test::freshOutputDir("png_check_truncated");
    const std::string png = validPng(dir);
    const std::vector<Chunk> chunks = chunksOf(png);
    const Chunk& idat = chunkOfType(chunks, "IDAT");
    const Chunk& iend = chunkOfType(chunks, "IEND");
    for (const size_t length : {size_t{0}, size_t{7}, size_t{8}, size_t{20}, idat.offset,
                                idat.offset + 8 + idat.length / 2, iend.offset, png.size() - 1}) {
        INFO("first " << length << " of " << png.size() << " bytes");
        CHECK_FALSE(check(dir, png.substr(0, length)));
    }
    INFO("and a missing file or one that is not a PNG");
    CHECK_FALSE(pngIsWhole(dir / "no-such.png", 64, 48));
    CHECK_FALSE(check(dir, "partial"));
}

TEST_CASE("a PNG with any CRC wrong, or bytes after IEND, fails the frame check", "[render][png]") {
    const fs::path dir = test::freshOutputDir("png_check_crc");
    const std::string png = validPng(dir);
    const std::vector<Chunk> chunks = chunksOf(png);
    for (const Chunk& chunk : chunks) {
        INFO("the CRC of " << chunk.type);
        std::string broken = png;
        broken[chunk.offset + 8 + chunk.length + 3] ^= 0x01;
        CHECK_FALSE(check(dir, broken));
    }
    INFO("a flipped bit inside the image data (its CRC no longer holds)");
    const Chunk& idat = chunkOfType(chunks, "IDAT");
    std::string flipped = png;
    flipped[idat.offset + 8 + idat.length / 2] ^= 0x10;
    CHECK_FALSE(check(dir, flipped));
    INFO("an ancillary chunk with a wrong CRC (libpng's default would only warn)");
    const Chunk& iend = chunkOfType(chunks, "IEND");
    CHECK_FALSE(check(dir, png.substr(0, iend.offset) +
                               pngChunk("tEXt", std::string("a\0b", 3), 1) +
                               png.substr(iend.offset)));
    INFO("bytes after IEND");
    CHECK_FALSE(check(dir, png + "x"));
    CHECK_FALSE(check(dir, png + pngChunk("IEND", "")));
}
