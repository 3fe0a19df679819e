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
    CHECK_THAT(specError("0-100", 100), Catch::Contains("out of range: the path has 100 frames"));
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

TEST_CASE("frame lists become ranges and a --frames spec that selects them again", "[render]") {
    const std::vector<int> frames{0, 1, 2, 5, 7, 8, 96};
    const std::vector<FrameRange> ranges = frameRanges(frames);
    CHECK(ranges == std::vector<FrameRange>{{0, 2}, {5, 5}, {7, 8}, {96, 96}});
    CHECK(frameSpecText(ranges) == "0-2,5,7-8,96");
    CHECK(parseFrameSpec(frameSpecText(ranges), 97) == frames);
    CHECK(frameSpecText(frameRanges(allFrames(97))) == "0-96");
    CHECK(frameRanges({}).empty());
}
