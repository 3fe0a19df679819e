#include <catch2/catch.hpp>

#include <fstream>

#include "core/error.h"
#include "image/frame_sequence.h"
#include "image_test_support.h"

using namespace flypath;

TEST_CASE("frame names have at least four digits", "[image]") {
    CHECK(frameFileName(0) == "frame_0000.png");
    CHECK(frameFileName(42) == "frame_0042.png");
    CHECK(frameFileName(12345) == "frame_12345.png");
}

TEST_CASE("scanFrames lists frames in numeric order and ignores other files", "[image]") {
    const auto dir = test::freshOutputDir("scan_frames");
    for (const char* name :
         {"frame_0010.png", "frame_0002.png", "frame_10000.png", "frame_0003.png",
          ".frame_0004.tmp-12.png", "frame_0005.png.tmp", "frame_x.png", "notes.txt"}) {
        std::ofstream(dir / name) << "x";
    }
    std::filesystem::create_directory(dir / "frame_0007.png");  // a directory, not a frame
    const auto frames = scanFrames(dir);
    REQUIRE(frames.size() == 4);
    CHECK(frames[0].number == 2);
    CHECK(frames[1].number == 3);
    CHECK(frames[2].number == 10);
    CHECK(frames[3].number == 10000);
    CHECK(frames[2].file.filename() == "frame_0010.png");
    const auto missing = missingFrames({frames[0], frames[1], frames[2]});
    CHECK(missing == std::vector<FrameRange>{{4, 9}});
}

TEST_CASE("frame numbers may be written with any number of digits", "[image]") {
    // Ten digits and more were silently dropped before.
    const auto dir = test::freshOutputDir("scan_frames_wide");
    for (const char* name : {"frame_0000000000000000003.png", "frame_0000000012.png",
                             "frame_2147483647.png", "frame_0005.png"}) {
        std::ofstream(dir / name) << "x";
    }
    const auto frames = scanFrames(dir);
    REQUIRE(frames.size() == 4);
    CHECK(frames[0].number == 3);
    CHECK(frames[1].number == 5);
    CHECK(frames[2].number == 12);
    CHECK(frames[3].number == 2147483647);
    CHECK(frames[0].file.filename() == "frame_0000000000000000003.png");

    // A number no frame can have is an error naming the file, not a silent skip.
    for (const char* name : {"frame_2147483648.png", "frame_99999999999999999999999.png"}) {
        const auto bad = test::freshOutputDir("scan_frames_too_wide");
        std::ofstream(bad / "frame_0001.png") << "x";
        std::ofstream(bad / name) << "x";
        CHECK_THROWS_WITH(scanFrames(bad), Catch::Contains(name) &&
                                               Catch::Contains("is beyond the largest flypath"));
    }
}

TEST_CASE("gaps are ranges, however far apart the frames are", "[image]") {
    // Frames 0 and 999999999 once built a list of a billion missing numbers
    // (4 GB, 42 s); now one range.
    const std::vector<FrameFile> frames{{0, "frame_0000.png"},
                                        {1, "frame_0001.png"},
                                        {5, "frame_0005.png"},
                                        {7, "frame_0007.png"},
                                        {999999999, "frame_999999999.png"}};
    const std::vector<FrameRange> missing = missingFrames(frames);
    CHECK(missing == std::vector<FrameRange>{{2, 4}, {6, 6}, {8, 999999998}});
    CHECK(countFrames(missing) == 3 + 1 + 999999991);
    CHECK(missingFrames({frames[0], frames[1]}).empty());
    CHECK(missingFrames({}).empty());
}

TEST_CASE("scanFrames rejects two files for one frame and a missing folder", "[image]") {
    const auto dir = test::freshOutputDir("scan_frames_duplicate");
    std::ofstream(dir / "frame_0007.png") << "x";
    std::ofstream(dir / "frame_7.png") << "x";
    CHECK_THROWS_WITH(scanFrames(dir), Catch::Contains("two files for frame 7"));
    CHECK_THROWS_AS(scanFrames(dir / "nope"), Error);
}

TEST_CASE("evenlySpacedIndices keeps the ends and spreads the rest", "[image]") {
    CHECK(evenlySpacedIndices(5, 10) == std::vector<int>{0, 1, 2, 3, 4});
    CHECK(evenlySpacedIndices(11, 3) == std::vector<int>{0, 5, 10});
    CHECK(evenlySpacedIndices(1000, 1) == std::vector<int>{0});
    const auto many = evenlySpacedIndices(1000, 48);
    REQUIRE(many.size() == 48);
    CHECK(many.front() == 0);
    CHECK(many.back() == 999);
    for (std::size_t i = 1; i < many.size(); ++i) {
        CHECK(many[i] > many[i - 1]);
        CHECK(many[i] - many[i - 1] <= 22);
    }
}

TEST_CASE("readRgbImage returns 8-bit RGB whatever the file holds", "[image]") {
    const auto dir = test::freshOutputDir("read_rgb");
    OIIO::ImageBuf grey(OIIO::ImageSpec(8, 4, 1, OIIO::TypeDesc::UINT8));
    const float half[1] = {0.5f};
    OIIO::ImageBufAlgo::fill(grey, half);
    REQUIRE(grey.write((dir / "grey.png").string()));
    OIIO::ImageBuf rgba(OIIO::ImageSpec(8, 4, 4, OIIO::TypeDesc::UINT16));
    const float colour[4] = {1.0f, 0.0f, 0.0f, 0.5f};
    OIIO::ImageBufAlgo::fill(rgba, colour);
    REQUIRE(rgba.write((dir / "rgba.png").string()));

    const OIIO::ImageBuf g = readRgbImage(dir / "grey.png");
    CHECK(g.nchannels() == 3);
    CHECK(g.spec().format == OIIO::TypeDesc::UINT8);
    float pixel[3];
    g.getpixel(3, 2, pixel);
    CHECK(pixel[0] == Approx(128.0f / 255.0f));
    CHECK(pixel[1] == pixel[0]);
    CHECK(pixel[2] == pixel[0]);
    const OIIO::ImageBuf c = readRgbImage(dir / "rgba.png");
    CHECK(c.nchannels() == 3);
    c.getpixel(0, 0, pixel);
    CHECK(pixel[0] == Approx(1.0f));
    CHECK(pixel[1] == Approx(0.0f));
    CHECK_THROWS_AS(readRgbImage(dir / "missing.png"), Error);
}

TEST_CASE("writeImageAtomically leaves no temporary behind", "[image]") {
    const auto dir = test::freshOutputDir("write_atomic");
    writeImageAtomically(test::syntheticFrame(1, 16, 8), dir / "out.png");
    CHECK(std::filesystem::exists(dir / "out.png"));
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++files;
    CHECK(files == 1);
    CHECK_THROWS_AS(writeImageAtomically(test::syntheticFrame(1, 16, 8), dir / "no" / "x.png"),
                    Error);
}
