#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "image/video_writer.h"
#include "image_test_support.h"

using namespace flypath;

namespace {

using test::captureOutput;

void writeScript(const std::filesystem::path& file, const std::string& body) {
    std::ofstream(file) << "#!/bin/sh\n" << body << "\n";
    ::chmod(file.c_str(), 0755);
}

}  // namespace

TEST_CASE("findExecutable searches PATH entries in order", "[image]") {
    const auto dir = test::freshOutputDir("find_executable");
    std::filesystem::create_directories(dir / "a");
    std::filesystem::create_directories(dir / "b");
    writeScript(dir / "b" / "tool", "exit 0");
    std::ofstream(dir / "a" / "tool") << "not executable";
    const auto found = findExecutable("tool", (dir / "a").string() + ":" + (dir / "b").string());
    REQUIRE(found);
    CHECK(*found == dir / "b" / "tool");
    CHECK_FALSE(findExecutable("tool", (dir / "a").string()));
    CHECK_FALSE(findExecutable("tool", ""));
}

TEST_CASE("without ffmpeg on PATH the error says how to install it", "[image]") {
    const auto dir = test::freshOutputDir("video_no_ffmpeg");
    test::ScopedEnv path("PATH", dir.string());
    try {
        VideoWriter writer(dir / "out.mp4", 64, 48, 24);
        FAIL("expected an error");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::ToolMissing);
        CHECK_THAT(e.what(), Catch::Contains("apt-get install ffmpeg"));
    }
    CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("an MP4 of odd-sized frames is padded to even and has every frame", "[image]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    const auto dir = test::freshOutputDir("video_writer");
    const auto file = dir / "out.mp4";
    VideoWriter writer(file, 65, 49, 12);
    CHECK(writer.encodedWidth() == 66);
    CHECK(writer.encodedHeight() == 50);
    for (int i = 0; i < 9; ++i)
        writer.append(test::syntheticFrame(i, 65, 49));
    CHECK_FALSE(std::filesystem::exists(file));
    writer.finish();
    REQUIRE(std::filesystem::exists(file));
    CHECK(std::filesystem::file_size(file) > 0);
    if (findExecutable("ffprobe", std::getenv("PATH"))) {
        const std::string probe = captureOutput(
            "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
            "stream=codec_name,width,height,pix_fmt,nb_read_frames,r_frame_rate "
            "-of csv=p=0 '" +
            file.string() + "'");
        CHECK(probe == "h264,66,50,yuv420p,12/1,9");
    }
}

TEST_CASE("an ffmpeg that fails is reported with its exit code, not a SIGPIPE", "[image]") {
    const auto dir = test::freshOutputDir("video_ffmpeg_fails");
    std::filesystem::create_directories(dir / "bin");
    writeScript(dir / "bin" / "ffmpeg", "echo 'fake ffmpeg: no encoder' >&2\nexit 3");
    test::ScopedEnv path("PATH", (dir / "bin").string());
    bool threw = false;
    try {
        VideoWriter writer(dir / "out.mp4", 320, 240, 24);
        // More than a socket buffer: the writes must notice that nobody reads.
        for (int i = 0; i < 50; ++i)
            writer.append(test::syntheticFrame(i, 320, 240));
        writer.finish();
    } catch (const Error& e) {
        threw = true;
        CHECK(e.code() == ExitCode::IoError);
        CHECK_THAT(e.what(), Catch::Contains("exited with code 3"));
        CHECK_THAT(e.what(), Catch::Contains("fake ffmpeg: no encoder"));
    }
    CHECK(threw);
    CHECK_FALSE(std::filesystem::exists(dir / "out.mp4"));
}

TEST_CASE("the MP4 has BT.709 tags, its index first, and --crf's quality", "[image]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    FLYPATH_SKIP_UNLESS(findExecutable("ffprobe", std::getenv("PATH")).has_value(), "ffprobe",
                        "apt-get install ffmpeg");
    const auto dir = test::freshOutputDir("video_tags");
    std::uintmax_t sizes[2] = {};
    const int crfs[2] = {18, 40};
    for (int k = 0; k < 2; ++k) {
        const auto file = dir / ("crf" + std::to_string(crfs[k]) + ".mp4");
        VideoWriter writer(file, 64, 48, 24, crfs[k]);
        for (int i = 0; i < 12; ++i)
            writer.append(test::syntheticFrame(i, 64, 48));
        writer.finish();
        sizes[k] = std::filesystem::file_size(file);
        CHECK(captureOutput(
                  "ffprobe -v error -select_streams v:0 -show_entries "
                  "stream=color_space,color_transfer,color_primaries,color_range -of csv=p=0 '" +
                  file.string() + "'") == "tv,bt709,bt709,bt709");
        // +faststart: the index (moov) before the data (mdat).
        CHECK(mp4IsComplete(file));
        std::ifstream in(file, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in), {}};
        CHECK(bytes.find("moov") < bytes.find("mdat"));
    }
    CHECK(sizes[0] > sizes[1]);  // a lower CRF keeps more

    // A short file (what a full disk leaves) is not a complete MP4.
    const auto whole = dir / "crf18.mp4";
    const auto cut = dir / "cut.mp4";
    std::filesystem::copy_file(whole, cut);
    std::filesystem::resize_file(cut, std::filesystem::file_size(whole) - 100);
    CHECK_FALSE(mp4IsComplete(cut));
    CHECK_FALSE(mp4IsComplete(dir / "missing.mp4"));
}
