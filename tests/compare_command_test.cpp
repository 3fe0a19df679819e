#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/frame_sequence.h"
#include "image/gif_writer.h"
#include "image/side_by_side.h"
#include "image/video_writer.h"
#include "image_commands/compare_command.h"
#include "image_test_support.h"
#include "pov/scene_writer.h"
#include "render/mode_renderer.h"
#include "report/motion_report.h"
#include "rotation/quaternion.h"

using namespace flypath;

namespace {

/// Options for tests/data/compare_tiny.yaml (the gimbal keys at 4 fps and
/// 32x24: 9 frames) into `dir`/out.
CompareOptions tinyOptions(const std::filesystem::path& dir, std::vector<std::string> modes) {
    CompareOptions options;
    options.pathFile = std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "compare_tiny.yaml";
    options.modes = std::move(modes);
    options.outDir = dir / "out";
    return options;
}

/// Stands in for the render runner: a frame coloured by the camera's forward
/// direction, so different orientations give different frames.
struct FakeRenderer {
    int calls = 0;
    int failFrame = -1;
    std::vector<std::vector<std::filesystem::path>> reuseSeen;
    std::vector<std::vector<Pose>> posesSeen;
    std::vector<std::vector<int>> framesSeen;
    std::vector<FrameNaming> namingSeen;

    ModeRenderOutcome operator()(const ModeRenderRequest& request, std::ostream&, std::ostream&) {
        ++calls;
        reuseSeen.push_back(request.reuseFrom);
        posesSeen.push_back(*request.poses);
        framesSeen.push_back(request.frames);
        namingSeen.push_back(request.naming);
        ModeRenderOutcome outcome;
        std::filesystem::create_directories(request.outDir / "frames");
        for (const Pose& pose : *request.poses) {
            if (!request.frames.empty() && std::find(request.frames.begin(), request.frames.end(),
                                                     pose.frame) == request.frames.end()) {
                continue;
            }
            if (pose.frame == failFrame) {
                ++outcome.failed;
                continue;
            }
            const Vec3 f = rotate(pose.orientation, Vec3(0, 0, 1));
            OIIO::ImageBuf frame(OIIO::ImageSpec(request.path->width, request.path->height, 3,
                                                 OIIO::TypeDesc::UINT8));
            const float colour[3] = {static_cast<float>(0.5 + 0.5 * f.x),
                                     static_cast<float>(0.5 + 0.5 * f.y),
                                     static_cast<float>(0.5 + 0.5 * f.z)};
            OIIO::ImageBufAlgo::fill(frame, colour);
            // Named as the request says, as the runner names them.
            writeImageAtomically(frame,
                                 OutputLayout(request.outDir, request.naming).image(pose.frame));
            ++outcome.rendered;
        }
        return outcome;
    }
};

/// compare_tiny.yaml with `edits` (each a text and its replacement) as
/// DIR/variant.yaml, its scene named by an absolute path.
std::filesystem::path tinyVariant(const std::filesystem::path& dir,
                                  const std::vector<std::pair<std::string, std::string>>& edits) {
    const std::filesystem::path data(FLYPATH_TEST_DATA_DIR);
    std::string text = readWholeFile(data / "compare_tiny.yaml");
    std::vector<std::pair<std::string, std::string>> all = edits;
    all.emplace_back("scene: compare_tiny.pov", "scene: " + (data / "compare_tiny.pov").string());
    for (const auto& [from, to] : all) {
        const std::size_t at = text.find(from);
        REQUIRE(at != std::string::npos);
        text.replace(at, from.size(), to);
    }
    const std::filesystem::path file = dir / "variant.yaml";
    std::ofstream(file) << text;
    return file;
}

const char* const kReportFiles[] = {ReportFiles::motionCsv,        ReportFiles::summaryCsv,
                                    ReportFiles::summaryText,      ReportFiles::speedPlot,
                                    ReportFiles::accelerationPlot, ReportFiles::deviationPlot};

}  // namespace

TEST_CASE("compare modes are parsed, checked and listed", "[compare]") {
    CHECK(parseCompareModes({"squad", "euler", "slerp"}).size() == 3);
    CHECK_THROWS_WITH(parseCompareModes({"squad", "eular"}),
                      Catch::Contains("unknown mode 'eular'") && Catch::Contains("squad-timed"));
    CHECK_THROWS_WITH(parseCompareModes({"squad", "squad"}), Catch::Contains("twice"));
    CHECK_THROWS_WITH(parseCompareModes({"squad"}), Catch::Contains("at least two"));
    CompareOptions options;
    options.pathFile = "paths/gimbal.yaml";
    CHECK(compareOutDir(options) == std::filesystem::path("out/gimbal-compare"));
}

TEST_CASE("compare on a tiny path writes every output", "[compare]") {
    const auto dir = test::freshOutputDir("compare_command");
    CompareOptions options = tinyOptions(dir, {"squad", "euler", "slerp"});
    FakeRenderer fake;
    std::ostringstream out, err;
    const int code = runCompare(options, std::ref(fake), out, err);
    INFO(out.str() << err.str());
    REQUIRE(code == 0);
    CHECK(fake.calls == 3);
    // Each mode may reuse the frames of the modes before it.
    REQUIRE(fake.reuseSeen.size() == 3);
    CHECK(fake.reuseSeen[0].empty());
    CHECK(fake.reuseSeen[2] ==
          std::vector<std::filesystem::path>{options.outDir / "squad", options.outDir / "euler"});

    for (const char* f : kReportFiles)
        CHECK(std::filesystem::exists(options.outDir / "report" / f));
    CHECK(std::filesystem::exists(options.outDir / "report" / CompareFiles::imageDifferenceCsv));
    const auto sideBySide = scanFrames(options.outDir / CompareFiles::sideBySideDir);
    CHECK(sideBySide.size() == 9);
    // Three mode panels and two heat maps.
    CHECK(readRgbImage(sideBySide[0].file).spec().width == 5 * 32 + 4 * 2);
    const GifInfo gif = inspectGif(options.outDir / CompareFiles::gif);
    CHECK(gif.frameCount == 9);
    CHECK(gif.delayCentiseconds == 25);  // 4 fps
    CHECK(std::filesystem::exists(options.outDir / CompareFiles::sheet));
    // The heat maps one by one, for the report page, which comes with its files.
    CHECK(scanFrames(options.outDir / CompareFiles::heatmapsDir / "euler").size() == 9);
    CHECK(scanFrames(options.outDir / CompareFiles::heatmapsDir / "slerp").size() == 9);
    CHECK_FALSE(std::filesystem::exists(options.outDir / CompareFiles::heatmapsDir / "squad"));
    for (const char* f : {"index.html", "report.js", "report.css", "report-data.js"})
        CHECK(std::filesystem::exists(options.outDir / "report" / f));
    CHECK_THAT(out.str(), Catch::Contains("wrote the report page " +
                                          (options.outDir / "report" / "index.html").string()));
    // The MP4 needs ffmpeg: the next case.
    // The summary table is printed last: its last row is the last mode.
    const std::string text = out.str();
    CHECK_THAT(text, Catch::Contains("max deviation from squad"));
    REQUIRE(text.size() > 2);
    const std::string lastLine = text.substr(text.rfind('\n', text.size() - 2) + 1);
    CHECK(lastLine.rfind("slerp ", 0) == 0);
}

TEST_CASE("compare on a tiny path writes the MP4 of the side-by-side frames", "[compare]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    const auto dir = test::freshOutputDir("compare_tiny_mp4");
    const CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    FakeRenderer fake;
    std::ostringstream out, err;
    const int code = runCompare(options, std::ref(fake), out, err);
    INFO(out.str() << err.str());
    REQUIRE(code == 0);
    const std::filesystem::path mp4 = options.outDir / CompareFiles::mp4;
    REQUIRE(std::filesystem::exists(mp4));
    CHECK(std::filesystem::file_size(mp4) > 0);
    CHECK_THAT(out.str(), Catch::Contains("wrote " + mp4.string()));
}

TEST_CASE("compare --no-render writes the same report and nothing else", "[compare]") {
    const auto dir = test::freshOutputDir("compare_no_render");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    options.noRender = true;
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);
    CHECK(fake.calls == 0);
    for (const char* f : kReportFiles)
        CHECK(std::filesystem::exists(options.outDir / "report" / f));
    CHECK_FALSE(std::filesystem::exists(options.outDir / CompareFiles::sideBySideDir));
    CHECK_FALSE(std::filesystem::exists(options.outDir / CompareFiles::gif));
    CHECK(std::filesystem::exists(options.outDir / "report" / "index.html"));
    // euler's peak speed is above squad's in the printed table.
    std::ifstream summary(options.outDir / "report" / ReportFiles::summaryCsv);
    std::string header, squad, euler;
    std::getline(summary, header);
    std::getline(summary, squad);
    std::getline(summary, euler);
    const double squadPeak = std::stod(squad.substr(squad.find(',') + 1));
    const double eulerPeak = std::stod(euler.substr(euler.find(',') + 1));
    CHECK(eulerPeak > squadPeak);
    CHECK_THAT(out.str(), Catch::Contains("euler"));
}

TEST_CASE("compare stops before the sequence when frames fail, keeping the report", "[compare]") {
    const auto dir = test::freshOutputDir("compare_failed");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    FakeRenderer fake;
    fake.failFrame = 4;
    std::ostringstream out, err;
    CHECK(runCompare(options, std::ref(fake), out, err) ==
          static_cast<int>(ExitCode::FramesFailed));
    CHECK_THAT(err.str(), Catch::Contains("failed"));
    CHECK(std::filesystem::exists(options.outDir / "report" / ReportFiles::motionCsv));
    CHECK(std::filesystem::exists(options.outDir / "report" / "index.html"));
    CHECK_FALSE(std::filesystem::exists(options.outDir / CompareFiles::gif));
}

TEST_CASE("compare reports a bad path file and writes nothing", "[compare]") {
    const auto dir = test::freshOutputDir("compare_bad_path");
    std::ofstream(dir / "bad.yaml") << "fps: -1\nkeys: []\n";
    CompareOptions options;
    options.pathFile = dir / "bad.yaml";
    options.modes = {"squad", "euler"};
    options.outDir = dir / "out";
    FakeRenderer fake;
    std::ostringstream out, err;
    CHECK_THROWS_AS(runCompare(options, std::ref(fake), out, err), InputError);
    CHECK_FALSE(std::filesystem::exists(options.outDir));
}

TEST_CASE("compare renders each mode once through the runner, reusing identical frames",
          "[compare][render]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const auto dir = test::freshOutputDir("compare_rendered");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    RenderOptions render;
    render.jobs = 2;
    render.progress = ProgressStyle::Quiet;
    std::vector<ModeRenderOutcome> outcomes;
    const ModeRenderer runner = runnerRenderer(render);
    const ModeRenderer recording = [&](const ModeRenderRequest& r, std::ostream& o,
                                       std::ostream& e) {
        outcomes.push_back(runner(r, o, e));
        return outcomes.back();
    };
    std::ostringstream out, err;
    const int code = runCompare(options, recording, out, err);
    INFO(out.str() << err.str());
    REQUIRE(code == 0);
    REQUIRE(outcomes.size() == 2);
    CHECK(outcomes[0].rendered == 9);
    // Both modes start and end at the keys' orientations: frames 0 and 8 are
    // the same camera, rendered once, and the other seven are rendered for euler.
    CHECK(outcomes[1].reused >= 2);
    CHECK(outcomes[1].rendered + outcomes[1].reused == 9);
    CHECK(outcomes[1].rendered >= 5);
    for (const char* f : kReportFiles)
        CHECK(std::filesystem::exists(options.outDir / "report" / f));
    CHECK(std::filesystem::exists(options.outDir / "report" / CompareFiles::imageDifferenceCsv));
    CHECK(scanFrames(options.outDir / "squad" / "frames").size() == 9);
    CHECK(scanFrames(options.outDir / "euler" / "frames").size() == 9);
    CHECK(scanFrames(options.outDir / CompareFiles::sideBySideDir).size() == 9);
    CHECK(inspectGif(options.outDir / CompareFiles::gif).frameCount == 9);
    CHECK(std::filesystem::exists(options.outDir / CompareFiles::sheet));
    // An MP4 exactly when ffmpeg is installed (without it compare warns and
    // still succeeds).
    CHECK(std::filesystem::exists(options.outDir / CompareFiles::mp4) == findFfmpeg().has_value());

    // A second run renders nothing.
    outcomes.clear();
    std::ostringstream out2, err2;
    REQUIRE(runCompare(options, recording, out2, err2) == 0);
    REQUIRE(outcomes.size() == 2);
    CHECK(outcomes[0].rendered == 0);
    CHECK(outcomes[1].rendered == 0);
    CHECK(outcomes[1].skipped == 9);
}

TEST_CASE("compare --frames renders and composes only the selected frames", "[compare]") {
    const auto dir = test::freshOutputDir("compare_frames");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    options.frames = "2-6x2";
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);
    REQUIRE(fake.framesSeen.size() == 2);
    CHECK(fake.framesSeen[0] == std::vector<int>{2, 4, 6});
    CHECK(fake.framesSeen[1] == std::vector<int>{2, 4, 6});
    const auto sideBySide = scanFrames(options.outDir / CompareFiles::sideBySideDir);
    REQUIRE(sideBySide.size() == 3);
    CHECK(sideBySide[0].number == 2);
    CHECK(sideBySide[2].number == 6);
    const GifInfo gif = inspectGif(options.outDir / CompareFiles::gif);
    CHECK(gif.frameCount == 3);
    // Every 2nd frame of a 4 fps path plays at 2 fps (50/100 s a frame), as
    // assemble plays a stride render.
    CHECK(gif.delayCentiseconds == 50);
    CHECK(gif.totalDelayCentiseconds == 150);
    // The motion report still covers all 9 frames (one row per frame and mode).
    std::ifstream motion(options.outDir / "report" / ReportFiles::motionCsv);
    int rows = -1;
    for (std::string line; std::getline(motion, line);)
        ++rows;
    CHECK(rows == 9 * 2);

    // A selection outside the path is bad input before anything renders (a
    // range that only ends past the last frame is cut there: frame_spec.h).
    options.frames = "12";
    FakeRenderer none;
    CHECK_THROWS_WITH(runCompare(options, std::ref(none), out, err),
                      Catch::Contains("out of range"));
    CHECK(none.calls == 0);
}

TEST_CASE("compare's GIF and MP4 of a stride selection are assemble's, at fps / stride",
          "[compare]") {
    FLYPATH_SKIP_WITHOUT_FFMPEG();
    FLYPATH_SKIP_UNLESS(findExecutable("ffprobe", std::getenv("PATH")).has_value(), "ffprobe",
                        "apt-get install ffmpeg");
    const auto dir = test::freshOutputDir("compare_stride_mp4");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    options.pathFile = tinyVariant(dir, {{"fps: 4", "fps: 6"}});  // 13 frames
    options.frames = "0-12x2";                                    // 7 frames at 6 / 2 = 3 fps
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);
    const std::filesystem::path mp4 = options.outDir / CompareFiles::mp4;
    REQUIRE(std::filesystem::exists(mp4));
    CHECK(test::captureOutput("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=r_frame_rate,nb_read_frames -of csv=p=0 '" +
                              mp4.string() + "'") == "3/1,7");
    // ffmpeg's GIF, as assemble writes it: frame i from round(100 i / 3)
    // hundredths, so delays of 33 and 34 that add up to 7 frames at 3 fps
    // (OpenImageIO's writer gives every frame 33).
    const GifInfo gif = inspectGif(options.outDir / CompareFiles::gif);
    CHECK(gif.frameCount == 7);
    CHECK(gif.minDelayCentiseconds == 33);
    CHECK(gif.maxDelayCentiseconds == 34);
    CHECK(gif.totalDelayCentiseconds == 233);
}

TEST_CASE("compare.gif and compare.mp4 keep every caption at 160 px per panel",
          "[compare][captions]") {
    // issue 15: at 160 px per panel the frame number and time were dropped,
    // also in the GIF and MP4. Two modes and a heat map, each 160 px wide.
    const auto dir = test::freshOutputDir("compare_captions");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    options.pathFile = tinyVariant(dir, {{"size: [32, 24]", "size: [160, 120]"}});
    options.frames = "0-8x4";
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);

    // Text is bright on the strips' dark ground: count such pixels in a rectangle.
    const auto textPixels = [](const OIIO::ImageBuf& image, int x0, int x1, int y0, int y1) {
        int count = 0;
        float p[3];
        for (int y = y0; y < y1; ++y) {
            for (int x = x0; x < x1; ++x) {
                image.getpixel(x, y, p);
                count += p[0] > 0.5f && p[1] > 0.5f && p[2] > 0.5f;
            }
        }
        return count;
    };
    const auto checkCaptions = [&](const OIIO::ImageBuf& frame, int minimum) {
        // The MP4 pads an odd size to even at the right and bottom (VideoWriter).
        const int width = 3 * 160 + 2 * kPanelGap;
        const int height = kPanelLabelHeight + 120 + kFrameCaptionHeight;
        REQUIRE(frame.spec().width - width >= 0);
        REQUIRE(frame.spec().width - width <= 1);
        REQUIRE(frame.spec().height - height >= 0);
        REQUIRE(frame.spec().height - height <= 1);
        for (int panel = 0; panel < 3; ++panel) {
            INFO("panel " << panel);
            const int x0 = panel * (160 + kPanelGap);
            CHECK(textPixels(frame, x0, x0 + 160, 0, kCaptionLineHeight) > minimum);
            CHECK(textPixels(frame, x0, x0 + 160, kCaptionLineHeight, kPanelLabelHeight) >
                  minimum / 2);
        }
        // "frame 0  0.000 s" under the panels.
        CHECK(textPixels(frame, 0, width, height - kFrameCaptionHeight, height) > 2 * minimum);
    };
    {
        INFO("compare.gif, first frame");
        checkCaptions(readRgbImage(options.outDir / CompareFiles::gif), 20);
    }
    if (findFfmpeg()) {
        INFO("compare.mp4, first frame");
        const std::filesystem::path still = dir / "mp4_frame0.png";
        REQUIRE(
            std::system(("ffmpeg -v error -y -i '" + (options.outDir / CompareFiles::mp4).string() +
                         "' -frames:v 1 '" + still.string() + "'")
                            .c_str()) == 0);
        checkCaptions(readRgbImage(still), 10);
    }
}

TEST_CASE("compare names every frame file as render names the path's frames", "[compare]") {
    // 10001 frames (0-10000): five digits in each mode's frames/, side_by_side/
    // and heatmaps/, so that they sort in frame order; two frames are composed.
    const auto dir = test::freshOutputDir("compare_naming");
    CompareOptions options = tinyOptions(dir, {"squad", "euler"});
    options.pathFile = tinyVariant(dir, {{"fps: 4", "fps: 1000"}, {"time: 2", "time: 10"}});
    options.frames = "0,10000";
    options.noMp4 = true;
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);
    REQUIRE(fake.namingSeen.size() == 2);
    CHECK(fake.namingSeen[0] == FrameNaming{5, 0});
    CHECK(fake.namingSeen[1] == FrameNaming{5, 0});
    for (const char* file : {"side_by_side/frame_00000.png", "side_by_side/frame_10000.png",
                             "heatmaps/euler/frame_10000.png", "euler/frames/frame_10000.png"}) {
        INFO(file);
        CHECK(std::filesystem::exists(options.outDir / file));
    }
    CHECK_FALSE(std::filesystem::exists(options.outDir / "side_by_side" / "frame_0000.png"));
    // The report page shows the frames by those names.
    CHECK_THAT(readWholeFile(options.outDir / "report" / "report-data.js"),
               Catch::Contains("frame_10000.png"));
}

TEST_CASE("compare gives a camera that an earlier mode shares that mode's pose exactly",
          "[compare]") {
    // compare_tiny.yaml has two keys: squad and slerp trace the same curve and
    // differ by rounding only; euler leaves it between the keys.
    const auto dir = test::freshOutputDir("compare_same_pose");
    const CompareOptions options = tinyOptions(dir, {"squad", "euler", "slerp"});
    FakeRenderer fake;
    std::ostringstream out, err;
    REQUIRE(runCompare(options, std::ref(fake), out, err) == 0);
    REQUIRE(fake.posesSeen.size() == 3);
    const std::vector<Pose>& squad = fake.posesSeen[0];
    const std::vector<Pose>& euler = fake.posesSeen[1];
    const std::vector<Pose>& slerp = fake.posesSeen[2];
    REQUIRE(squad.size() == 9);
    const auto scene = [](const Pose& pose) { return frameSceneText(pose, "scene.pov", 32, 24); };
    int differentFromSquad = 0;
    for (std::size_t i = 0; i < squad.size(); ++i) {
        INFO("frame " << i);
        // The same scene text, hence the same content hash: rendered once.
        CHECK(scene(slerp[i]) == scene(squad[i]));
        if (scene(euler[i]) != scene(squad[i]))
            ++differentFromSquad;
    }
    // Between the keys euler looks elsewhere and keeps its own pose.
    CHECK(differentFromSquad >= 5);
}
