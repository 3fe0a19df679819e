#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "render_test_support.h"
#include "report/report_page.h"

using namespace flypath;

namespace {

ReportPage twoFramePage() {
    ReportPage page;
    page.title = "flypath compare: a<b>.yaml (squad, euler)";
    page.pathFileName = "a<b>.yaml";
    page.pathText = "fps: 4\n# \xff not UTF-8\n";
    page.checkText = "a<b>.yaml: valid, no warnings\n";
    page.fps = 4.0;
    page.frames = {0, 1};
    page.frameFiles = {"frame_0000.png", "frame_0001.png"};
    page.keyTimes = {0.0, 0.25};
    page.keyPositions = {Vec3(0, 1, 2), Vec3(3, 4, 5)};
    page.positions = {Vec3(0, 1, 2), Vec3(3, 4, 5)};
    page.modes = {{"squad", "../squad/frames/", "", "", {Vec3(0, 0, 1), Vec3(1, 0, 0)}},
                  {"euler",
                   "../euler/frames/",
                   "../heatmaps/euler/",
                   "|euler - squad|",
                   {Vec3(0, 0, 1), Vec3(0, -1, 0)}}};
    page.motionCsv = "frame,time,mode,angular_speed_deg_s\n0,0,squad,1\n";
    page.links = {{"compare.gif", "../compare.gif"}};
    return page;
}

}  // namespace

TEST_CASE("report page: URLs relative to the page's folder", "[report]") {
    CHECK(relativeUrl("out/c/report", "out/c/squad/frames", true) == "../squad/frames/");
    CHECK(relativeUrl("out/c", "out/c/frames", true) == "frames/");
    CHECK(relativeUrl("out/c", "out/c", true).empty());
    CHECK(relativeUrl("out/c/report", "out/c/compare.gif", false) == "../compare.gif");
}

TEST_CASE("report page: the data is JSON the page reads", "[report]") {
    const nlohmann::json data = nlohmann::json::parse(reportPageJson(twoFramePage()));
    CHECK(data["fps"] == 4.0);
    CHECK(data["frames"] == nlohmann::json::array({0, 1}));
    CHECK(data["frame_files"][1] == "frame_0001.png");
    CHECK(data["modes"][0]["frames"] == "../squad/frames/");
    CHECK_FALSE(data["modes"][0].contains("heatmap"));
    CHECK(data["modes"][1]["heatmap"] == "../heatmaps/euler/");
    CHECK(data["keys"][1]["position"] == nlohmann::json::array({3.0, 4.0, 5.0}));
    // The map: the camera's x and z, each mode's view direction's x and z.
    CHECK(data["map"]["x"] == nlohmann::json::array({0.0, 3.0}));
    CHECK(data["map"]["z"] == nlohmann::json::array({2.0, 5.0}));
    CHECK(data["map"]["modes"][1]["dx"] == nlohmann::json::array({0.0, 0.0}));
    CHECK(data["map"]["modes"][0]["dx"] == nlohmann::json::array({0.0, 1.0}));
    CHECK(data["motion_csv"] == "frame,time,mode,angular_speed_deg_s\n0,0,squad,1\n");
    CHECK_FALSE(data.contains("rendered_frames"));
    // A byte that is not UTF-8 becomes U+FFFD instead of invalid JSON.
    CHECK(data["path_text"] == "fps: 4\n# \xef\xbf\xbd not UTF-8\n");
}

TEST_CASE("report page: index.html names its files relative to itself", "[report]") {
    const auto dir = test::freshOutputDir("report_page");
    writeReportPage(twoFramePage(), dir / "index.html", dir / "report");
    const std::string html = readWholeFile(dir / "index.html");
    CHECK_THAT(html, Catch::Contains("<script src=\"report/report.js\">"));
    CHECK_THAT(html, Catch::Contains("<script src=\"report/report-data.js\">"));
    CHECK_THAT(html, Catch::Contains("href=\"report/report.css\""));
    CHECK_THAT(html, Catch::Contains("<title>flypath compare: a&lt;b&gt;.yaml (squad, euler)"));
    CHECK(readWholeFile(dir / "report" / ReportPageFiles::script) == reportPageScript());
    CHECK(readWholeFile(dir / "report" / ReportPageFiles::style) == reportPageStyle());
    // The embedded page is the source file, byte for byte.
    CHECK(readWholeFile(std::filesystem::path(FLYPATH_SOURCE_DIR) / "src/report/page/report.js") ==
          reportPageScript());
    const std::string data = readWholeFile(dir / "report" / ReportPageFiles::data);
    REQUIRE(data.rfind("flypathReport(", 0) == 0);
    CHECK(data.substr(data.size() - 3) == ");\n");
    CHECK_NOTHROW(nlohmann::json::parse(data.substr(14, data.size() - 17)));
}
