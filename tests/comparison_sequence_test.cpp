#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "image/comparison_sequence.h"
#include "image/gif_writer.h"
#include "image/side_by_side.h"
#include "image/video_writer.h"
#include "image_test_support.h"

using namespace flypath;

TEST_CASE("the comparison sequence has a panel per mode and a heat map per further mode",
          "[compare]") {
    const auto dir = test::freshOutputDir("comparison_sequence");
    // Mode a and b share frames 0 and 1 and differ from frame 2 on.
    test::writeSyntheticFrames(dir / "a" / "frames", 6, 40, 30);
    std::filesystem::create_directories(dir / "b" / "frames");
    for (int i = 0; i < 6; ++i) {
        test::syntheticFrame(i < 2 ? i : i + 3, 40, 30)
            .write((dir / "b" / "frames" / frameFileName(i)).string());
    }
    // A stale side-by-side frame from a longer run is removed.
    test::writeSyntheticFrames(dir / "side_by_side", 1, 8, 8);
    std::filesystem::rename(dir / "side_by_side" / "frame_0000.png",
                            dir / "side_by_side" / "frame_0009.png");

    SequenceOutputs outputs;
    outputs.fps = 5;
    outputs.gif = dir / "compare.gif";
    outputs.sheet = dir / "compare_sheet.png";
    std::ostringstream warnings;
    const std::vector<int> frames{0, 1, 2, 3, 4, 5};
    const std::vector<double> times{0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
    const ComparisonResult result = writeComparisonSequence(
        {{"squad", dir / "a" / "frames", {0, 0, 0, 0, 0, 0}},
         {"euler", dir / "b" / "frames", {0, 1, 2, 3, 4, 5}}},
        frames, times, dir / "side_by_side", FrameNaming{}, outputs, warnings);

    const auto sideBySide = scanFrames(dir / "side_by_side");
    REQUIRE(sideBySide.size() == 6);
    CHECK(sideBySide.back().number == 5);
    const OIIO::ImageBuf first = readRgbImage(sideBySide.front().file);
    CHECK(first.spec().width == 3 * 40 + 2 * kPanelGap);
    CHECK(first.spec().height == 30 + kPanelLabelHeight + kFrameCaptionHeight);

    REQUIRE(result.differences.size() == 6);
    CHECK(result.differences[0].mode == "euler");
    CHECK(result.differences[0].difference.maxError == 0.0);
    CHECK(result.differences[1].difference.maxError == 0.0);
    CHECK(result.differences[2].difference.maxError > 0.1);

    // The heat map panel is dark where frames agree (frame 0) and not at frame 2.
    auto heatSum = [&](const OIIO::ImageBuf& image) {
        float sum = 0, p[3];
        for (int y = kPanelLabelHeight; y < kPanelLabelHeight + 30; ++y) {
            for (int x = 2 * (40 + kPanelGap); x < image.spec().width; ++x) {
                image.getpixel(x, y, p);
                sum += p[0] + p[1] + p[2];
            }
        }
        return sum;
    };
    CHECK(heatSum(first) < 0.1f * 40 * 30);
    CHECK(heatSum(readRgbImage(sideBySide[2].file)) > 0.5f * 40 * 30);

    REQUIRE(result.sequence.gif);
    // assemble's GIF: ffmpeg's from the side-by-side files when it is installed.
    CHECK(result.sequence.gif->writtenByFfmpeg == findFfmpeg().has_value());
    CHECK(inspectGif(dir / "compare.gif").frameCount == 6);
    CHECK(inspectGif(dir / "compare.gif").delayCentiseconds == 20);
    CHECK(std::filesystem::exists(dir / "compare_sheet.png"));

    writeDifferenceCsv(result, "squad", dir / "image_difference.csv");
    std::ifstream csv(dir / "image_difference.csv");
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    CHECK(header ==
          "frame,mode,reference,mean_abs_difference,max_abs_difference,fraction_pixels_differing");
    CHECK(row == "0,euler,squad,0,0,0");
    CHECK(heatmapLabel("euler", "squad") == "|euler - squad|");
}

TEST_CASE("a missing frame of one mode is an error naming it", "[compare]") {
    const auto dir = test::freshOutputDir("comparison_missing");
    test::writeSyntheticFrames(dir / "a", 3, 16, 12);
    test::writeSyntheticFrames(dir / "b", 2, 16, 12);
    SequenceOutputs outputs;
    outputs.gif = dir / "compare.gif";
    std::ostringstream warnings;
    CHECK_THROWS_WITH(
        writeComparisonSequence({{"squad", dir / "a", {}}, {"euler", dir / "b", {}}}, {0, 1, 2},
                                {0.0, 0.1, 0.2}, dir / "sbs", FrameNaming{}, outputs, warnings),
        Catch::Contains("frame 2 of euler is missing"));
    CHECK_FALSE(std::filesystem::exists(dir / "compare.gif"));
}

TEST_CASE("compare_sheet.png keeps 160 px per panel, so its captions read as in the frames",
          "[image][compare][captions]") {
    // Five panels of 320x240 frames: squeezed into 360 px they were unreadable.
    const auto dir = test::freshOutputDir("comparison_sheet");
    for (const char* mode : {"a", "b", "c"})
        test::writeSyntheticFrames(dir / mode, 2, 320, 240);
    SequenceOutputs outputs;
    outputs.fps = 4;
    outputs.sheet = dir / "compare_sheet.png";
    std::ostringstream warnings;
    writeComparisonSequence(
        {{"squad", dir / "a", {0, 0}}, {"euler", dir / "b", {0, 10}}, {"slerp", dir / "c", {0, 0}}},
        {0, 1}, {0.0, 0.25}, dir / "sbs", FrameNaming{}, outputs, warnings);
    const OIIO::ImageBuf sheet = readRgbImage(dir / "compare_sheet.png");
    const int composedWidth = 5 * kSheetPanelWidth + 4 * kPanelGap;
    // Each thumbnail is a whole frame composed at 160 px per panel (not scaled down).
    CHECK(sheet.spec().width >= composedWidth);
    CHECK(sheet.spec().width < 3 * composedWidth);
    const OIIO::ImageBuf frame = readRgbImage(dir / "sbs" / "frame_0000.png");
    CHECK(frame.spec().width == 5 * 320 + 4 * kPanelGap);
}

TEST_CASE("side-by-side frames and heat maps are named as render names a path's frames",
          "[compare]") {
    // A path of 10001 frames (0-10000): five digits for every name, so that
    // they sort in frame order; the modes' frames are read by the same names.
    const auto dir = test::freshOutputDir("comparison_naming");
    const FrameNaming naming = FrameNaming::forFrames(10001);
    REQUIRE(naming.digits == 5);
    for (const char* mode : {"a", "b"}) {
        std::filesystem::create_directories(dir / mode);
        for (int frame : {0, 10000}) {
            test::syntheticFrame(frame == 0 ? 0 : 1, 16, 12)
                .write((dir / mode / (naming.stem(frame) + ".png")).string());
        }
    }
    SequenceOutputs outputs;
    outputs.fps = 4;
    outputs.gif = dir / "compare.gif";
    std::ostringstream warnings;
    writeComparisonSequence({{"squad", dir / "a", {}}, {"euler", dir / "b", {}}}, {0, 10000},
                            {0.0, 10.0}, dir / "sbs", naming, outputs, warnings, dir / "heat");
    for (const char* file : {"sbs/frame_00000.png", "sbs/frame_10000.png",
                             "heat/euler/frame_00000.png", "heat/euler/frame_10000.png"}) {
        INFO(file);
        CHECK(std::filesystem::exists(dir / file));
    }
    CHECK_FALSE(std::filesystem::exists(dir / "sbs" / "frame_0000.png"));
    CHECK(inspectGif(dir / "compare.gif").frameCount == 2);
}
