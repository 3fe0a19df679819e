#include <catch2/catch.hpp>

#include <cmath>
#include "core/error.h"

#include "image/frame_sequence.h"
#include "image/gif_writer.h"
#include "image_test_support.h"

using namespace flypath;

TEST_CASE("GIF delays are whole hundredths, at least 2", "[image]") {
    CHECK(gifTiming(10).delayCentiseconds == 10);
    CHECK(gifTiming(25).delayCentiseconds == 4);
    CHECK(gifTiming(25).playbackFps == Approx(25.0));
    CHECK(gifTiming(24).delayCentiseconds == 4);   // plays at 25 fps
    CHECK(gifTiming(30).delayCentiseconds == 3);   // plays at 33.3 fps
    CHECK(gifTiming(60).delayCentiseconds == 2);   // 1.67 rounds to 2
    CHECK(gifTiming(200).delayCentiseconds == 2);  // 0.5 would play as 10 in browsers
    CHECK(gifTiming(0.5).delayCentiseconds == 200);
    CHECK_THROWS_AS(gifTiming(0.0), Error);
}

TEST_CASE("an animated GIF reads back with every frame, its timing and looping", "[image]") {
    const auto dir = test::freshOutputDir("gif_writer");
    const auto file = dir / "anim.gif";
    for (double fps : {10.0, 24.0}) {
        std::filesystem::remove(file);
        GifWriter writer(file, 40, 30, fps);
        for (int i = 0; i < 7; ++i)
            writer.append(test::syntheticFrame(i, 40, 30));
        CHECK_FALSE(std::filesystem::exists(file));  // only a temporary so far
        const GifInfo written = writer.finish();
        CHECK(written.frameCount == 7);

        const GifInfo info = inspectGif(file);
        CHECK(info.frameCount == 7);
        CHECK(info.width == 40);
        CHECK(info.height == 30);
        CHECK(info.delayCentiseconds == gifTiming(fps).delayCentiseconds);
        CHECK(info.loopCount == 0);
    }
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++files;
    CHECK(files == 1);
}

TEST_CASE("an unfinished GIF leaves nothing behind, a wrong frame size is refused", "[image]") {
    const auto dir = test::freshOutputDir("gif_unfinished");
    {
        GifWriter writer(dir / "anim.gif", 40, 30, 10);
        writer.append(test::syntheticFrame(0, 40, 30));
        CHECK_THROWS_AS(writer.append(test::syntheticFrame(1, 30, 30)), Error);
    }
    CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("ffmpeg's GIF has every frame, delays that average the rate, and loops", "[image]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    const auto dir = test::freshOutputDir("gif_ffmpeg");
    test::writeSyntheticFrames(dir / "frames", 25, 40, 30);
    for (const double fps : {10.0, 24.0, 30.0}) {
        const auto file = dir / "anim.gif";
        std::filesystem::remove(file);
        FfmpegGifWriter writer(file, 40, 30, fps);
        for (const FrameFile& f : scanFrames(dir / "frames"))
            writer.append(f.file);
        CHECK_FALSE(std::filesystem::exists(file));
        const GifInfo info = writer.finish({});
        CHECK(info.writtenByFfmpeg);
        const GifInfo back = inspectGif(file);
        CHECK(back.frameCount == 25);
        CHECK(back.width == 40);
        CHECK(back.loopCount == 0);
        // 24 fps: 4 or 5 hundredths, 25 frames in round(2500 / 24) = 104.
        CHECK(back.minDelayCentiseconds == static_cast<int>(std::floor(100 / fps)));
        CHECK(back.maxDelayCentiseconds == static_cast<int>(std::ceil(100 / fps)));
        CHECK(back.totalDelayCentiseconds == std::lround(2500 / fps));
        CHECK(delaysAverage(back, fps));
        // OpenImageIO's writer: one delay for all frames, 24 fps as 25.
        GifInfo oneDelay = back;
        oneDelay.minDelayCentiseconds = oneDelay.maxDelayCentiseconds =
            gifTiming(fps).delayCentiseconds;
        oneDelay.totalDelayCentiseconds = 25LL * gifTiming(fps).delayCentiseconds;
        CHECK(delaysAverage(oneDelay, fps) == (fps == 10.0));
    }
    // Only the GIF is left: the frame list and the palette are removed.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file() ? 1 : 0;
    CHECK(files == 1);
}

TEST_CASE("an unfinished ffmpeg GIF leaves nothing behind", "[image]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    const auto dir = test::freshOutputDir("gif_ffmpeg_unfinished");
    test::writeSyntheticFrames(dir / "frames", 3, 40, 30);
    {
        FfmpegGifWriter writer(dir / "anim.gif", 40, 30, 24);
        for (const FrameFile& f : scanFrames(dir / "frames"))
            writer.append(f.file);
    }
    CHECK_THROWS_AS(FfmpegGifWriter(dir / "fast.gif", 40, 30, 60), Error);  // above 50 fps
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file() ? 1 : 0;
    CHECK(files == 0);
}
