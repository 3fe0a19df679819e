#include <catch2/catch.hpp>

#include <sstream>

#include "core/error.h"
#include "image/sequence_assembler.h"
#include "image/video_writer.h"
#include "image_test_support.h"

using namespace flypath;

TEST_CASE("assembleFrames writes GIF, contact sheet and MP4 from an explicit list", "[image]") {
    // Without ffmpeg: the next case checks the GIF and the sheet.
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    const auto dir = test::freshOutputDir("assemble_frames");
    test::writeSyntheticFrames(dir / "frames", 12, 64, 48);
    const auto frames = scanFrames(dir / "frames");
    REQUIRE(frames.size() == 12);
    SequenceOutputs outputs;
    outputs.fps = 10;
    outputs.gif = dir / "anim.gif";
    outputs.sheet = dir / "sheet.png";
    outputs.mp4 = dir / "anim.mp4";
    outputs.sheetOptions.maxThumbnails = 5;
    std::ostringstream warnings;
    const SequenceResult result = assembleFrames(frames, outputs, warnings);
    CHECK(result.frames == 12);
    REQUIRE(result.gif);
    CHECK(result.gif->frameCount == 12);
    CHECK(result.gif->delayCentiseconds == 10);
    CHECK(result.sheetWritten);
    CHECK(std::filesystem::exists(dir / "sheet.png"));
    CHECK(result.mp4Written);
    CHECK(result.mp4Error.empty());
    CHECK(std::filesystem::exists(dir / "anim.mp4"));
}

TEST_CASE("without ffmpeg the other outputs are still written", "[image]") {
    const auto dir = test::freshOutputDir("assemble_no_ffmpeg");
    test::writeSyntheticFrames(dir / "frames", 4, 32, 24);
    const auto frames = scanFrames(dir / "frames");
    SequenceOutputs outputs;
    outputs.gif = dir / "anim.gif";
    outputs.sheet = dir / "sheet.png";
    outputs.mp4 = dir / "anim.mp4";
    std::ostringstream warnings;
    SequenceResult result;
    {
        test::ScopedEnv path("PATH", (dir / "frames").string());
        result = assembleFrames(frames, outputs, warnings);
    }
    CHECK(result.ffmpegMissing);
    CHECK_FALSE(result.mp4Written);
    CHECK_THAT(warnings.str(), Catch::Contains("apt-get install ffmpeg"));
    CHECK(std::filesystem::exists(dir / "anim.gif"));
    CHECK(std::filesystem::exists(dir / "sheet.png"));
    CHECK_FALSE(std::filesystem::exists(dir / "anim.mp4"));
}

TEST_CASE("frames of different sizes are refused with the frame named", "[image]") {
    const auto dir = test::freshOutputDir("assemble_mixed_sizes");
    test::writeSyntheticFrames(dir / "frames", 3, 32, 24);
    test::syntheticFrame(3, 40, 24).write((dir / "frames" / "frame_0003.png").string());
    SequenceOutputs outputs;
    outputs.gif = dir / "anim.gif";
    outputs.sheet = dir / "sheet.png";
    std::ostringstream warnings;
    CHECK_THROWS_WITH(assembleFrames(scanFrames(dir / "frames"), outputs, warnings),
                      Catch::Contains("40x24"));
    CHECK_FALSE(std::filesystem::exists(dir / "anim.gif"));
    CHECK_FALSE(std::filesystem::exists(dir / "sheet.png"));
}
