#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "image_test_support.h"
#include "render/frame_spec.h"
#include "render/manifest.h"
#include "render/output_folder.h"
#include "render/output_layout.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

RenderRecord tinyRecord(const std::string& selection = "0-9") {
    RenderRecord record;
    record.pathFile = "/paths/tiny.yaml";
    record.orientation = "squad";
    record.fps = 24;
    record.startTime = 0.5;
    record.width = 40;
    record.height = 30;
    record.quality = "preview";
    record.frameCount = 10;
    record.selection = selection;
    return record;
}

/// PNG frames of `width` x `height` in OUTDIR/frames, numbered as `frames` say.
void writeFrames(const fs::path& outDir, const std::vector<int>& frames, int width, int height) {
    const OutputLayout layout(outDir);
    layout.create();
    for (const int frame : frames)
        test::syntheticFrame(frame, width, height).write(layout.image(frame).string());
}

std::vector<int> numbersIn(const fs::path& dir) {
    std::vector<int> numbers;
    for (const FrameFile& f : scanFrames(dir))
        numbers.push_back(f.number);
    return numbers;
}

}  // namespace

TEST_CASE("frame file names pad to the path's last number, at least 4 digits", "[render]") {
    CHECK(FrameNaming::forFrames(10).stem(7) == "frame_0007");
    CHECK(FrameNaming::forFrames(10000).digits == 4);  // the last is 9999
    CHECK(FrameNaming::forFrames(10001).digits == 5);
    CHECK(FrameNaming::forFrames(10001).stem(7) == "frame_00007");
    CHECK(FrameNaming::forFrames(10000, 1).digits == 5);  // the last is 10000
    CHECK(FrameNaming::forFrames(10, 1).stem(0) == "frame_0001");
    CHECK(FrameNaming::forFrames(10, 1).frameOf(1) == 0);
    // Names of one path sort as their frames do.
    const FrameNaming naming = FrameNaming::forFrames(12000);
    CHECK(naming.stem(9999) < naming.stem(10000));
    CHECK(OutputLayout("out", naming).image(3) == fs::path("out/frames/frame_00003.png"));
}

TEST_CASE("selectionStep is the step of an evenly spaced selection", "[render]") {
    CHECK(selectionStep(parseFrameSpec("0-96x4", 97)) == 4);
    CHECK(selectionStep({0, 2, 5}) == 1);
    CHECK(selectionStep({7}) == 1);
}

TEST_CASE("the manifest records the render, a name that is not UTF-8 stays valid JSON",
          "[render]") {
    RenderManifest manifest;
    RenderRecord record = tinyRecord("0-9x3");
    record.pathFile = "/paths/caf\xff\xe9.yaml";  // Latin-1 bytes, not UTF-8
    manifest.setRecord(record);
    manifest.set(3, {"0123456789abcdef", 0.125});
    const std::string json = manifest.toJson();
    CHECK(json.find('\xff') == std::string::npos);
    // Another reader (nlohmann's strict parser) takes it.
    const nlohmann::json parsed = nlohmann::json::parse(json);
    CHECK(parsed["render"]["path"] == "/paths/caf\xef\xbf\xbd\xef\xbf\xbd.yaml");  // U+FFFD twice
    CHECK(parsed["render"]["size"] == nlohmann::json::array({40, 30}));
    CHECK(parsed["frames"]["3"]["hash"] == "0123456789abcdef");

    const RenderManifest back = RenderManifest::parse(json, "m.json");
    REQUIRE(back.record());
    CHECK(back.record()->pathFile == jsonText(record.pathFile));
    CHECK(back.record()->fps == 24);
    CHECK(back.record()->startTime == 0.5);
    CHECK(back.record()->selection == "0-9x3");
    CHECK(back.record()->frameCount == 10);
    CHECK(back.dropped().empty());

    // A damaged record is left out and named; the frames stay.
    const RenderManifest damaged = RenderManifest::parse(
        R"({"flypath_manifest": 1, "render": {"path": 3}, "frames": {"1": {"hash": "0123456789abcdef"}}})",
        "m.json");
    CHECK_FALSE(damaged.record());
    CHECK(damaged.frames().size() == 1);
    CHECK(damaged.dropped() == std::vector<std::string>{"the render record: no path text"});
}

TEST_CASE("an output folder refuses a render of another size, --force replaces its frames",
          "[render]") {
    const fs::path dir = test::freshOutputDir("folder_size");
    std::ostringstream err;
    claimOutputFolder(dir, tinyRecord(), false, err);
    writeFrames(dir, {0, 1, 2}, 40, 30);
    std::ofstream(dir / OutputLayout::kGif) << "old gif";

    RenderRecord smaller = tinyRecord();
    smaller.width = 20;
    smaller.height = 15;
    try {
        claimOutputFolder(dir, smaller, false, err);
        FAIL("a render at 20x15 was let into a folder of 40x30 frames");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::BadInput);
        CHECK_THAT(e.what(), Catch::Contains("holds frames at 40x30; this render is at 20x15") &&
                                 Catch::Contains(
                                     "-o " + (dir.parent_path() / "folder_size-20x15").string()) &&
                                 Catch::Contains("--force"));
    }
    CHECK(numbersIn(dir / "frames") == std::vector<int>{0, 1, 2});  // nothing changed
    CHECK(RenderManifest::load(manifestFile(dir)).record()->width == 40);

    RenderRecord finalQuality = tinyRecord();
    finalQuality.quality = "final";
    CHECK_THROWS_WITH(claimOutputFolder(dir, finalQuality, false, err),
                      Catch::Contains("preview quality; this render is final quality"));
    RenderRecord other = tinyRecord();
    other.pathFile = "/paths/other.yaml";
    CHECK_THROWS_WITH(claimOutputFolder(dir, other, false, err),
                      Catch::Contains("of /paths/tiny.yaml; this render is of /paths/other.yaml"));

    const FolderClaim claim = claimOutputFolder(dir, smaller, true, err);
    CHECK(claim.cleared);
    CHECK(numbersIn(dir / "frames").empty());
    CHECK_FALSE(fs::exists(dir / OutputLayout::kGif));
    CHECK(RenderManifest::load(manifestFile(dir)).record()->width == 20);
}

TEST_CASE("an output folder refuses a render in another orientation mode, --force replaces",
          "[render]") {
    // The record stored the mode but let a render of another mode add its
    // frames: a `--frames 0-2 --orientation euler` run left squad's frames 3-9.
    const fs::path dir = test::freshOutputDir("folder_orientation");
    std::ostringstream err;
    claimOutputFolder(dir, tinyRecord(), false, err);
    writeFrames(dir, {0, 1, 2, 3}, 40, 30);

    RenderRecord euler = tinyRecord("0-2");
    euler.orientation = "euler";
    try {
        claimOutputFolder(dir, euler, false, err);
        FAIL("a euler render was let into a folder of squad frames");
    } catch (const Error& e) {
        CHECK(e.code() == ExitCode::BadInput);
        CHECK_THAT(e.what(),
                   Catch::Contains("holds frames in squad orientation; this render is in euler "
                                   "orientation") &&
                       Catch::Contains("-o " +
                                       (dir.parent_path() / "folder_orientation-euler").string()) &&
                       Catch::Contains("--force"));
    }
    CHECK(numbersIn(dir / "frames") == std::vector<int>{0, 1, 2, 3});  // nothing changed
    CHECK(RenderManifest::load(manifestFile(dir)).record()->orientation == "squad");

    const FolderClaim claim = claimOutputFolder(dir, euler, true, err);
    CHECK(claim.cleared);
    CHECK(numbersIn(dir / "frames").empty());
    CHECK_THAT(err.str(), Catch::Contains("removed the frames in squad orientation"));
    CHECK(RenderManifest::load(manifestFile(dir)).record()->orientation == "euler");
    CHECK(claim.record.selection == "0-2");

    // A record without a mode (an older flypath's) takes any.
    const fs::path old = test::freshOutputDir("folder_orientation_unrecorded");
    RenderRecord unrecorded = tinyRecord();
    unrecorded.orientation.clear();
    claimOutputFolder(old, unrecorded, false, err);
    writeFrames(old, {0}, 40, 30);
    CHECK_NOTHROW(claimOutputFolder(old, euler, false, err));
}

TEST_CASE("a folder without a record is judged by its frames' sizes", "[render]") {
    const fs::path dir = test::freshOutputDir("folder_legacy");
    writeFrames(dir, {0, 1}, 40, 30);
    RenderRecord smaller = tinyRecord();
    smaller.width = 20;
    smaller.height = 15;
    std::ostringstream err;
    CHECK_THROWS_WITH(claimOutputFolder(dir, smaller, false, err),
                      Catch::Contains("holds frames at 40x30; this render is at 20x15"));
    CHECK_NOTHROW(claimOutputFolder(dir, tinyRecord(), false, err));  // the same size: adopted
    CHECK(pngSize(OutputLayout(dir).image(0)) == std::make_pair(40, 30));
}

TEST_CASE("renders with the same settings add up their selections", "[render]") {
    const fs::path dir = test::freshOutputDir("folder_selection");
    std::ostringstream err;
    claimOutputFolder(dir, tinyRecord("0-9x3"), false, err);
    CHECK(claimOutputFolder(dir, tinyRecord("1"), false, err).record.selection == "0-1,3-9x3");
    CHECK(claimOutputFolder(dir, tinyRecord("0-9"), false, err).record.selection == "0-9");
    // Another frame count (the path was edited): this run's selection alone.
    RenderRecord shorter = tinyRecord("0-6");
    shorter.frameCount = 7;
    CHECK(claimOutputFolder(dir, shorter, false, err).record.selection == "0-6");
    CHECK(err.str().empty());
}

TEST_CASE("frames the path no longer has are reported, and removed with --force", "[render]") {
    const fs::path dir = test::freshOutputDir("folder_stale");
    std::ostringstream err;
    claimOutputFolder(dir, tinyRecord(), false, err);
    writeFrames(dir, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 40, 30);
    RenderRecord shorter = tinyRecord("0-6");
    shorter.frameCount = 7;
    FolderClaim claim = claimOutputFolder(dir, shorter, false, err);
    CHECK(claim.staleFrames == std::vector<FrameRange>{{7, 9}});
    CHECK_THAT(err.str(), Catch::Contains("holds 3 frame files the path no longer has (7-9; it "
                                          "has 7 frames): assemble leaves them out"));
    CHECK(numbersIn(dir / "frames").size() == 10);
    err.str("");
    claim = claimOutputFolder(dir, shorter, true, err);
    CHECK_THAT(err.str(),
               Catch::Contains("--force: removed 3 frame files the path no longer has (7-9)"));
    CHECK(numbersIn(dir / "frames") == std::vector<int>{0, 1, 2, 3, 4, 5, 6});
}
