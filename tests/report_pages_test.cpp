#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "image_commands/report_pages.h"
#include "path/path_file.h"
#include "path/sampling.h"
#include "render/output_layout.h"
#include "render_test_support.h"
#include "report/path_motion.h"
#include "report/report_page.h"

using namespace flypath;

namespace {

/// report-data.js's JSON.
nlohmann::json pageData(const std::filesystem::path& assetsDir) {
    const std::string text = readWholeFile(assetsDir / ReportPageFiles::data);
    const std::string prefix = "flypathReport(";
    REQUIRE(text.rfind(prefix, 0) == 0);
    return nlohmann::json::parse(text.substr(prefix.size(), text.size() - prefix.size() - 3));
}

CameraPath tinyPath() {
    return loadPathFileOrThrow(std::filesystem::path(FLYPATH_TEST_DATA_DIR) / "compare_tiny.yaml");
}

}  // namespace

TEST_CASE("render's page shows the frames on disk, with motion.csv beside it", "[report]") {
    const auto dir = test::freshOutputDir("render_page");
    const CameraPath path = tinyPath();
    const OutputLayout layout(dir);
    writeFileAtomically(layout.image(0), "a frame");
    writeFileAtomically(layout.image(3), "a frame");
    CHECK(writeRenderPage(path, OrientationMode::Squad, layout) == dir / "index.html");
    CHECK_THAT(readWholeFile(dir / "index.html"),
               Catch::Contains("<script src=\"report/report.js\">"));
    const nlohmann::json data = pageData(dir / "report");
    CHECK(data["rendered_frames"] == nlohmann::json::array({0, 3}));
    CHECK(data["frames"].size() == 9);
    CHECK(data["frame_files"][3] == layout.image(3).filename().string());
    REQUIRE(data["modes"].size() == 1);
    CHECK(data["modes"][0]["name"] == "squad");
    CHECK(data["modes"][0]["frames"] == "frames/");
    CHECK(data["fps"] == 4.0);
    CHECK(data["key_times"] == nlohmann::json::array({0.0, 2.0}));
    // The curves come from motion.csv, written beside the page's data.
    const std::string csv = readWholeFile(dir / "report" / ReportFiles::motionCsv);
    CHECK(data["motion_csv"] == csv);
    CHECK(csv.rfind("frame,time,mode,", 0) == 0);
    CHECK(data["path_text"] == readWholeFile(path.file));
    CHECK_THAT(data["check_text"].get<std::string>(), Catch::Contains("valid"));
    CHECK(data["links"] ==
          nlohmann::json::array({{{"label", "motion.csv"}, {"href", "report/motion.csv"}}}));
    // The camera looks the way its sampled pose says, frame by frame.
    const std::vector<Pose> poses = sampleTrack(path, OrientationMode::Squad);
    const Vec3 forward = rotate(poses[4].orientation, Vec3(0, 0, 1));
    CHECK(data["map"]["modes"][0]["dz"][4].get<double>() == Approx(forward.z).margin(1e-6));
    CHECK(data["map"]["x"][4].get<double>() == Approx(poses[4].position.x).margin(1e-6));
}

TEST_CASE("compare's page names each mode's frames and heat maps from report/", "[report]") {
    const auto dir = test::freshOutputDir("compare_page");
    const CameraPath path = tinyPath();
    const std::vector<OrientationMode> modes = {OrientationMode::Squad, OrientationMode::Euler};
    const MotionReport report = measurePathMotion(path, modes);
    const std::vector<ModeSummary> summary = writeMotionReport(report, dir / "report");
    // Every frame of both modes and the heat maps, but euler's frame 2 and the
    // heat map of frame 5.
    for (int frame = 0; frame < 9; ++frame) {
        for (const char* mode : {"squad", "euler"}) {
            if (frame != 2 || mode != std::string("euler"))
                writeFileAtomically(OutputLayout(dir / mode).image(frame), "a frame");
        }
        if (frame != 5) {
            writeFileAtomically(dir / "heatmaps" / "euler" / OutputLayout().image(frame).filename(),
                                "a map");
        }
    }
    CHECK(writeComparePage(path, report, summary, dir, true) == dir / "report" / "index.html");
    nlohmann::json data = pageData(dir / "report");
    CHECK(data["rendered"] == true);
    CHECK(data["rendered_frames"] == nlohmann::json::array({0, 1, 3, 4, 6, 7, 8}));
    writeFileAtomically(OutputLayout(dir / "euler").image(2), "a frame");
    writeFileAtomically(dir / "heatmaps" / "euler" / OutputLayout().image(5).filename(), "a map");
    writeComparePage(path, report, summary, dir, true);
    data = pageData(dir / "report");
    CHECK_FALSE(data.contains("rendered_frames"));  // all of them
    CHECK(data["modes"][0]["frames"] == "../squad/frames/");
    CHECK_FALSE(data["modes"][0].contains("heatmap"));
    CHECK(data["modes"][1]["frames"] == "../euler/frames/");
    CHECK(data["modes"][1]["heatmap"] == "../heatmaps/euler/");
    CHECK(data["modes"][1]["heatmap_label"] == "|euler - squad|");
    CHECK(data["summary"][1]["mode"] == "euler");
    CHECK(data["summary"][1]["max_deviation_deg"].get<double>() == Approx(summary[1].maxDeviation));
    // Without frames the page says so.
    writeComparePage(path, report, summary, dir, false);
    CHECK(pageData(dir / "report")["rendered"] == false);
}
