#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "render/frame_spec.h"

using namespace flypath;

namespace {

// The message of the Error(BadInput) a bad spec throws ("" if none is thrown).
std::string specError(const std::string& spec, int frameCount = 100) {
    try {
        parseFrameSpec(spec, frameCount);
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::BadInput);
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("frame specs: single frames, ranges, steps and lists", "[render]") {
    CHECK(parseFrameSpec("7", 10) == std::vector<int>{7});
    CHECK(parseFrameSpec("0-4", 10) == std::vector<int>{0, 1, 2, 3, 4});
    CHECK(parseFrameSpec("0-9x3", 10) == std::vector<int>{0, 3, 6, 9});
    CHECK(parseFrameSpec("1-8x3", 10) == std::vector<int>{1, 4, 7});
    CHECK(parseFrameSpec("5,9,2-3", 10) == std::vector<int>{2, 3, 5, 9});
    CHECK(parseFrameSpec("3,3,2-4", 10) == std::vector<int>{2, 3, 4});  // duplicates once
    CHECK(parseFrameSpec("0-99", 100).size() == 100);
    CHECK(parseFrameSpec("4-4", 10) == std::vector<int>{4});
    CHECK(allFrames(3) == std::vector<int>{0, 1, 2});
}

TEST_CASE("frame specs: a range past the last frame is cut there, and says so", "[render]") {
    std::string cut;
    CHECK(parseFrameSpec("40-49", 45, &cut) == std::vector<int>{40, 41, 42, 43, 44});
    CHECK(cut == "--frames: '40-49' cut at the last frame, 44 (the path has 45 frames)");
    cut.clear();
    CHECK(parseFrameSpec("0-9,38-60x4", 45, &cut) ==
          std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 38, 42});
    CHECK_THAT(cut, Catch::Contains("'38-60x4' cut"));
    cut.clear();
    CHECK(parseFrameSpec("0-44", 45, &cut).size() == 45);
    CHECK(cut.empty());  // nothing cut, nothing said
    CHECK_THAT(specError("45-49", 45), Catch::Contains("out of range"));  // starts past the end
    CHECK_THAT(specError("45", 45), Catch::Contains("(0-44)"));           // a single frame
}

TEST_CASE("chunks: contiguous runs of the selection, the last cut short", "[render]") {
    const std::vector<int> every = allFrames(45);
    CHECK(chunkCount(45, 10) == 5);
    CHECK(chunkCount(40, 10) == 4);
    CHECK(chunkCount(0, 10) == 0);
    CHECK(chunkCount(1, 10) == 1);
    CHECK(frameChunk(every, 10, 0) == parseFrameSpec("0-9", 45));
    CHECK(frameChunk(every, 10, 3) == parseFrameSpec("30-39", 45));
    CHECK(frameChunk(every, 10, 4) == parseFrameSpec("40-44", 45));
    CHECK(frameChunk(every, 10, 5).empty());  // past the end
    CHECK(frameChunk(every, 10, -1).empty());
    // Chunks of a selection, not of frame numbers: every third frame, in twos.
    const std::vector<int> stride = parseFrameSpec("0-44x3", 45);
    CHECK(frameChunk(stride, 2, 1) == std::vector<int>{6, 9});
    CHECK(frameChunk(stride, 2, 7) == std::vector<int>{42});
    // The chunks of a selection are the selection, in order, each frame once.
    std::vector<int> joined;
    for (int k = 0; k < chunkCount(stride.size(), 4); ++k) {
        const std::vector<int> chunk = frameChunk(stride, 4, k);
        joined.insert(joined.end(), chunk.begin(), chunk.end());
    }
    CHECK(joined == stride);
}

TEST_CASE("bad frame specs give a clear error", "[render]") {
    CHECK_THAT(specError(""), Catch::Contains("empty"));
    CHECK_THAT(specError("abc"), Catch::Contains("'abc' is not a frame number"));
    CHECK_THAT(specError("-3"), Catch::Contains("not a range"));
    CHECK_THAT(specError("5-"), Catch::Contains("not a range"));
    CHECK_THAT(specError("9-2"), Catch::Contains("ends before it starts"));
    CHECK_THAT(specError("0-9x0"), Catch::Contains("step"));
    CHECK_THAT(specError("0-9x"), Catch::Contains("step"));
    CHECK_THAT(specError("0-9x-2"), Catch::Contains("step"));
    CHECK_THAT(specError("1,,2"), Catch::Contains("empty item"));
    CHECK_THAT(specError("1,"), Catch::Contains("empty item"));
    CHECK_THAT(specError(" 1"), Catch::Contains("not a frame number"));
    CHECK_THAT(specError("1.5"), Catch::Contains("not a frame number"));
    CHECK_THAT(specError("99999999999999999999"), Catch::Contains("not a frame number"));
    CHECK_THAT(specError("100-109", 100), Catch::Contains("out of range: the path has 100 frames"));
    CHECK_THAT(specError("120", 100), Catch::Contains("(0-99)"));
    CHECK_THAT(specError("0-99", 100), Catch::Equals(""));
}

TEST_CASE("image sizes parse as WIDTHxHEIGHT", "[render]") {
    int w = 0;
    int h = 0;
    parseImageSize("64x48", w, h);
    CHECK(w == 64);
    CHECK(h == 48);
    for (const char* bad : {"", "64", "64x", "x48", "0x48", "64x0", "64X48", "-1x5", "6.4x48"}) {
        INFO(bad);
        CHECK_THROWS_AS(parseImageSize(bad, w, h), Error);
    }
}

TEST_CASE("frame ranges are described compactly", "[render]") {
    const std::vector<FrameRange> ranges{{2, 4}, {6, 6}, {8, 2147483646}};
    CHECK(describeFrameRanges(ranges, 10) == "2-4, 6, 8-2147483646");
    CHECK(describeFrameRanges(ranges, 2) == "2-4, 6, ...");
    CHECK(describeFrameRanges({}, 10).empty());
    CHECK(countFrames(ranges) == 3 + 1 + 2147483639LL);
}

TEST_CASE("parseImageSize allows at most 2147483647 pixels, POV-Ray's int", "[render]") {
    int width = 0;
    int height = 0;
    CHECK_THROWS_WITH(parseImageSize("100000x100000", width, height),
                      Catch::Contains("10000000000 pixels") && Catch::Contains("2147483647"));
    CHECK_THROWS_WITH(parseImageSize("2147483647x2", width, height),
                      Catch::Contains("4294967294 pixels"));
    parseImageSize("46340x46340", width, height);  // 2147395600 pixels
    CHECK(width == 46340);
    CHECK(height == 46340);
}

TEST_CASE("frame lists become ranges", "[render]") {
    const std::vector<int> frames{0, 1, 2, 5, 7, 8, 96};
    CHECK(frameRanges(frames) == std::vector<FrameRange>{{0, 2}, {5, 5}, {7, 8}, {96, 96}});
    CHECK(frameRanges({1, 2, 3, 7, 9, 10}) == std::vector<FrameRange>{{1, 3}, {7, 7}, {9, 10}});
    CHECK(frameRanges({}).empty());
}

TEST_CASE("formatFrameSpec writes a selection that parseFrameSpec reads back", "[render]") {
    CHECK(formatFrameSpec({0, 1, 2, 5, 7, 8, 96}) == "0-2,5,7-8,96");
    CHECK(formatFrameSpec(allFrames(97)) == "0-96");
    CHECK(formatFrameSpec({0, 4, 8, 12}) == "0-12x4");
    CHECK(formatFrameSpec({0, 1, 2, 3}) == "0-3");
    CHECK(formatFrameSpec({3, 7}) == "3,7");
    CHECK(formatFrameSpec({0, 1, 3, 6, 9}) == "0-1,3-9x3");
    CHECK(formatFrameSpec({5}) == "5");
    CHECK(formatFrameSpec({}).empty());
    std::mt19937 random(15);
    for (int round = 0; round < 200; ++round) {
        std::vector<int> frames;
        for (int f = 0; f < 60; ++f) {
            if (random() % 3 == 0)
                frames.push_back(f);
        }
        if (frames.empty())
            continue;
        INFO(formatFrameSpec(frames));
        CHECK(parseFrameSpec(formatFrameSpec(frames), 60) == frames);
    }
}
