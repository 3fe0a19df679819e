#include <catch2/catch.hpp>

#include "image/comparison_sequence.h"
#include "image/heatmap.h"
#include "image/side_by_side.h"
#include "image_test_support.h"

using namespace flypath;

namespace {

/// Pixels in `roi` of `image` brighter than the strip behind the text.
int brightPixels(const OIIO::ImageBuf& image, const OIIO::ROI& roi) {
    int count = 0;
    float p[3];
    for (int y = roi.ybegin; y < roi.yend; ++y) {
        for (int x = roi.xbegin; x < roi.xend; ++x) {
            image.getpixel(x, y, p);
            count += p[0] > 0.5f && p[1] > 0.5f && p[2] > 0.5f;
        }
    }
    return count;
}

OIIO::ROI rows(const OIIO::ROI& columns, int y0, int y1) {
    return OIIO::ROI(columns.xbegin, columns.xend, y0, y1, 0, 1, 0, 3);
}

}  // namespace

TEST_CASE("side by side at 160 px per panel: every caption whole, legible and present",
          "[image][compare][captions]") {
    // The longest names there are, and the widest deviation.
    const OIIO::ImageBuf a = test::syntheticFrame(0, 160, 120);
    const OIIO::ImageBuf b = test::syntheticFrame(4, 160, 120);
    const OIIO::ImageBuf heat = differenceHeatmap(a, b, kHeatmapGain);
    const std::vector<Panel> panels{
        {&a, "squad-timed", deviationCaption(0.0, "squad-timed", true), std::nullopt},
        {&b, "look-at", deviationCaption(179.99, "squad-timed", false), std::nullopt},
        {&heat, heatmapLabel("look-at", "squad-timed"), {}, 1.0 / kHeatmapGain}};
    SideBySideLayout layout;
    const OIIO::ImageBuf frame = composeSideBySide(panels, "frame 1234  51.417 s", &layout);
    CHECK(frame.spec().width == 3 * 160 + 2 * kPanelGap);
    CHECK(frame.spec().height == kPanelLabelHeight + 120 + kFrameCaptionHeight);
    REQUIRE(layout.panels.size() == 3);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        INFO("panel " << i << ": " << panels[i].label);
        // Legible: no smaller than 10 px; whole: inside the panel's margins.
        CHECK(layout.labelFont[i] >= 10);
        CHECK(layout.labelWidth[i] <= 160 - 8);
        CHECK(layout.detailFont[i] >= 10);
        CHECK(layout.detailWidth[i] <= 160 - 8);
        // Drawn: both lines of the strip hold text.
        const OIIO::ROI column = layout.panels[i];
        CHECK(brightPixels(frame, rows(column, 0, kCaptionLineHeight)) > 20);
        CHECK(brightPixels(frame, rows(column, kCaptionLineHeight, kPanelLabelHeight)) > 10);
    }
    CHECK(layout.captionFont == kCaptionFontSize);
    CHECK(brightPixels(frame, layout.caption) > 40);
}

TEST_CASE("side by side: the caption stays when panels are narrow, the font shrinks",
          "[image][compare][captions]") {
    const OIIO::ImageBuf a = test::syntheticFrame(0, 64, 48);
    SideBySideLayout layout;
    const OIIO::ImageBuf frame = composeSideBySide(
        {{&a, "squad-timed", deviationCaption(12.5, "squad", false), std::nullopt},
         {&a, "euler", "reference", std::nullopt}},
        "frame 7  0.292 s", &layout);
    CHECK(layout.labelFont[0] < kCaptionFontSize);
    CHECK(layout.labelFont[0] >= kMinCaptionFont);
    CHECK(layout.captionFont >= kMinCaptionFont);
    CHECK(brightPixels(frame, layout.caption) > 20);
}

TEST_CASE("heat maps get a colour bar: the map's own colours from 0 to where it saturates",
          "[image][compare][captions]") {
    const OIIO::ImageBuf a = test::syntheticFrame(0, 160, 120);
    const OIIO::ImageBuf heat = differenceHeatmap(a, a, kHeatmapGain);
    SideBySideLayout layout;
    const OIIO::ImageBuf frame =
        composeSideBySide({{&a, "squad", "reference", std::nullopt},
                           {&heat, heatmapLabel("euler", "squad"), {}, 1.0 / kHeatmapGain}},
                          "frame 0  0.000 s", &layout);
    REQUIRE(layout.colourBars.size() == 2);
    CHECK_FALSE(layout.colourBars[0].defined());
    const OIIO::ROI bar = layout.colourBars[1];
    REQUIRE(bar.defined());
    CHECK(bar.width() >= 80);
    CHECK(bar.height() >= 8);

    // The bar's ends and middle are the heat map's colours for a difference of 0,
    // 1/gain (the top) and half of it: made by heat maps of flat images.
    auto flat = [](float v) {
        OIIO::ImageBuf image(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8));
        const float c[3] = {v, v, v};
        OIIO::ImageBufAlgo::fill(image, c);
        return image;
    };
    auto mapped = [&](float difference) {
        const OIIO::ImageBuf h = differenceHeatmap(flat(0.0f), flat(difference), kHeatmapGain);
        std::array<float, 3> p{};
        h.getpixel(0, 0, p.data());
        return p;
    };
    auto barAt = [&](int x) {
        std::array<float, 3> p{};
        frame.getpixel(x, (bar.ybegin + bar.yend) / 2, p.data());
        return p;
    };
    const float tolerance = 3.0f / 255.0f;
    const auto low = mapped(0.0f), top = mapped(0.5f), half = mapped(0.25f);
    for (int c = 0; c < 3; ++c) {
        CHECK(barAt(bar.xbegin)[c] == Approx(low[c]).margin(tolerance));
        CHECK(barAt(bar.xend - 1)[c] == Approx(top[c]).margin(tolerance));
        // The middle pixel is within a pixel's step of half the scale.
        CHECK(barAt((bar.xbegin + bar.xend - 1) / 2)[c] == Approx(half[c]).margin(0.04));
    }
    // The scale's labels, "0" left of the bar and "0.5+" right of it.
    const OIIO::ROI column = layout.panels[1];
    CHECK(brightPixels(frame, OIIO::ROI(column.xbegin, bar.xbegin, bar.ybegin - 2, bar.yend + 3, 0,
                                        1, 0, 3)) > 3);
    CHECK(brightPixels(frame, OIIO::ROI(bar.xend, column.xend, bar.ybegin - 2, bar.yend + 3, 0, 1,
                                        0, 3)) > 10);
}
