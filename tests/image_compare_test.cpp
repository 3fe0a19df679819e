#include <catch2/catch.hpp>

#include "core/error.h"
#include "image/heatmap.h"
#include "image/image_compare.h"
#include "image/side_by_side.h"
#include "image_test_support.h"

using namespace flypath;

TEST_CASE("compareImages measures how much two frames differ", "[image][compare]") {
    const OIIO::ImageBuf a = test::syntheticFrame(0, 40, 40);
    const OIIO::ImageBuf b = test::syntheticFrame(5, 40, 40);
    const ImageDifference same = compareImages(a, a);
    CHECK(same.meanError == 0.0);
    CHECK(same.maxError == 0.0);
    CHECK(same.fractionDiffering == 0.0);
    const ImageDifference d = compareImages(a, b);
    CHECK(d.meanError > 0.0);
    CHECK(d.maxError > 0.2);
    CHECK(d.fractionDiffering > 0.9);  // the backgrounds differ everywhere
    CHECK_THROWS_AS(compareImages(a, test::syntheticFrame(0, 20, 40)), Error);
}

TEST_CASE("the heat map is dark where frames agree and bright where they differ",
          "[image][compare]") {
    OIIO::ImageBuf a(OIIO::ImageSpec(20, 10, 3, OIIO::TypeDesc::UINT8));
    const float grey[3] = {0.5f, 0.5f, 0.5f};
    OIIO::ImageBufAlgo::fill(a, grey);
    OIIO::ImageBuf b;
    b.copy(a);
    const float white[3] = {1.0f, 1.0f, 1.0f};
    OIIO::ImageBufAlgo::fill(b, white, OIIO::ROI(10, 20, 0, 10, 0, 1, 0, 3));
    const OIIO::ImageBuf heat = differenceHeatmap(a, b);
    CHECK(heat.spec().width == 20);
    CHECK(heat.nchannels() == 3);
    CHECK(heat.spec().format == OIIO::TypeDesc::UINT8);
    float same[3], differ[3];
    heat.getpixel(2, 5, same);
    heat.getpixel(15, 5, differ);
    CHECK(same[0] + same[1] + same[2] < 0.1f);
    CHECK(differ[0] + differ[1] + differ[2] > 2.0f);  // 0.5 difference at gain 2: the top
}

TEST_CASE("side-by-side frames put labelled panels left to right", "[image][compare]") {
    const OIIO::ImageBuf a = test::syntheticFrame(0, 30, 20);
    const OIIO::ImageBuf b = test::syntheticFrame(5, 30, 20);
    const OIIO::ImageBuf frame = composeSideBySide(
        {{&a, "squad", {}, std::nullopt}, {&b, "euler", {}, std::nullopt}}, "frame 3");
    CHECK(frame.spec().width == 30 + kPanelGap + 30);
    CHECK(frame.spec().height == 20 + kPanelLabelHeight + kFrameCaptionHeight);
    float got[3], want[3];
    frame.getpixel(30 + kPanelGap + 1, kPanelLabelHeight + 1, got);
    b.getpixel(1, 1, want);
    CHECK(got[0] == Approx(want[0]));
    CHECK(got[2] == Approx(want[2]));
    // Something (the label) was drawn in the first strip.
    bool bright = false;
    for (int x = 0; x < 30; ++x) {
        for (int y = 0; y < kPanelLabelHeight; ++y) {
            frame.getpixel(x, y, got);
            bright = bright || got[0] > 0.5f;
        }
    }
    CHECK(bright);
    const OIIO::ImageBuf tall = test::syntheticFrame(0, 30, 21);
    CHECK_THROWS_AS(
        composeSideBySide({{&a, "a", {}, std::nullopt}, {&tall, "b", {}, std::nullopt}}), Error);
}
