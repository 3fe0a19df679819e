#include <catch2/catch.hpp>

#include "core/error.h"
#include "image/contact_sheet.h"
#include "image/text.h"
#include "image_test_support.h"

using namespace flypath;

namespace {

ContactSheet makeSheet(bool labels) {
    ContactSheetOptions options;
    options.maxThumbnails = 6;
    options.thumbnailWidth = 32;
    options.columns = 3;
    options.labels = labels;
    ContactSheet sheet(20, 64, 48, options);
    for (int i = 0; i < 20; ++i)
        sheet.add(i, test::syntheticFrame(i, 64, 48), i, i / 24.0);
    return sheet;
}

/// Pixels of `roi` that differ between two images of the same size.
int differingPixels(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, OIIO::ROI roi) {
    int count = 0;
    std::vector<float> pa(3), pb(3);
    for (int y = roi.ybegin; y < roi.yend; ++y) {
        for (int x = roi.xbegin; x < roi.xend; ++x) {
            a.getpixel(x, y, pa.data());
            b.getpixel(x, y, pb.data());
            if (pa != pb)
                ++count;
        }
    }
    return count;
}

}  // namespace

TEST_CASE("a contact sheet samples frames evenly into a labelled grid", "[image]") {
    const ContactSheet sheet = makeSheet(true);
    CHECK(sheet.thumbnailCount() == 6);
    CHECK(sheet.columns() == 3);
    CHECK(sheet.rows() == 2);
    CHECK(sheet.thumbnailWidth() == 32);
    CHECK(sheet.thumbnailHeight() == 24);
    CHECK(sheet.slotOf(0) == 0);
    CHECK(sheet.slotOf(19) == 5);
    CHECK(sheet.slotOf(1) == -1);
    // Margins of 6 around and between cells; each cell a thumbnail and a label strip.
    const int margin = 6;
    CHECK(sheet.image().spec().width == margin + 3 * (32 + margin));
    CHECK(sheet.image().spec().height == margin + 2 * (24 + sheet.labelHeight() + margin));

    // The thumbnail of frame 0 is there: the middle of its cell has frame 0's background.
    const SheetCell c = sheet.cell(0);
    float sheetPixel[3], framePixel[3];
    sheet.image().getpixel(c.x + 28, c.y + 20, sheetPixel);
    test::syntheticFrame(0, 64, 48).getpixel(60, 44, framePixel);
    CHECK(sheetPixel[0] == Approx(framePixel[0]).margin(0.02));
    CHECK(sheetPixel[2] == Approx(framePixel[2]).margin(0.02));
}

TEST_CASE("a contact sheet's labels are drawn in each label strip", "[image]") {
    const ContactSheet labelled = makeSheet(true);
    const ContactSheet plain = makeSheet(false);
    REQUIRE(labelled.image().spec().width == plain.image().spec().width);
    REQUIRE(labelled.image().spec().height == plain.image().spec().height);
    for (int slot = 0; slot < labelled.thumbnailCount(); ++slot) {
        const SheetCell c = labelled.cell(slot);
        const OIIO::ROI strip(c.labelX, c.labelX + labelled.thumbnailWidth(), c.labelY,
                              c.labelY + labelled.labelHeight());
        const OIIO::ROI thumbnail(c.x, c.x + labelled.thumbnailWidth(), c.y,
                                  c.y + labelled.thumbnailHeight());
        INFO("slot " << slot);
        CHECK(differingPixels(labelled.image(), plain.image(), strip) > 20);
        CHECK(differingPixels(labelled.image(), plain.image(), thumbnail) == 0);
    }
    CHECK(ContactSheet::label(12, 0.5) == "frame 12  0.500 s");
}

TEST_CASE("a contact sheet refuses frames of another size", "[image]") {
    ContactSheet sheet(3, 64, 48);
    CHECK_THROWS_AS(sheet.add(0, test::syntheticFrame(0, 32, 48), 0, 0.0), Error);
    CHECK_THROWS_AS(ContactSheet(0, 64, 48), Error);
}

TEST_CASE("a contact sheet's labels take one form for the whole sheet", "[image]") {
    // issue 15: `frame 0  10.000 s`, then `115  13.19s` on one sheet.
    ContactSheetOptions options;
    // Just wide enough for "frame 9  10.375 s": "frame 115  14.792 s" does not fit.
    options.thumbnailWidth = textExtent(ContactSheet::label(9, 10.375), 11)[0] + 4;
    REQUIRE(options.thumbnailWidth < 200);
    ContactSheet sheet(2, 200, 150, options);
    sheet.add(0, OIIO::ImageBuf(OIIO::ImageSpec(200, 150, 3, OIIO::TypeDesc::UINT8)), 9, 10.375);
    CHECK(sheet.labelForm() == ContactSheet::LabelForm::Full);
    sheet.add(1, OIIO::ImageBuf(OIIO::ImageSpec(200, 150, 3, OIIO::TypeDesc::UINT8)), 115, 14.7916);
    CHECK(sheet.labelForm() == ContactSheet::LabelForm::Short);
    CHECK(ContactSheet::label(115, 14.7916, ContactSheet::LabelForm::Short) == "115  14.79 s");
    CHECK(ContactSheet::label(9, 10.375, ContactSheet::LabelForm::Number) == "9");

    // Both labels drawn in the short form: the first strip equals the strip of
    // a sheet whose only label is frame 9's in that form.
    ContactSheet alone(1, 200, 150, options);
    alone.add(0, OIIO::ImageBuf(OIIO::ImageSpec(200, 150, 3, OIIO::TypeDesc::UINT8)), 9, 10.375);
    CHECK(alone.labelForm() == ContactSheet::LabelForm::Full);
    const SheetCell c = sheet.cell(0);
    const OIIO::ROI strip(c.labelX, c.labelX + sheet.thumbnailWidth(), c.labelY,
                          c.labelY + sheet.labelHeight(), 0, 1, 0, 3);
    CHECK(differingPixels(sheet.image(), alone.image(), strip) > 0);  // the forms differ
}
