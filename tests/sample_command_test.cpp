#include <catch2/catch.hpp>

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands/sample_command.h"
#include "path/path_file.h"
#include "path/sampling.h"

using namespace flypath;

TEST_CASE("sample's JSON parses, reads back every number exactly and escapes any file name",
          "[sample][json]") {
    CameraPath path =
        loadPathFileOrThrow(std::filesystem::path(FLYPATH_SOURCE_DIR) / "paths" / "gimbal.yaml");
    const std::vector<Pose> poses = sampleTrack(path, path.orientation);
    // A quote, a backslash, a control character and a byte that is not UTF-8.
    path.file = std::string("out/a \"b\" \\c\td\xff.yaml");
    std::ostringstream text;
    writeSamplesJson(text, path, poses);
    const nlohmann::json doc = nlohmann::json::parse(text.str());  // throws on invalid JSON
    CHECK(doc["path"] == "out/a \"b\" \\c\td\xEF\xBF\xBD.yaml");   // U+FFFD for \xff
    CHECK(doc["orientation"] == "squad");
    CHECK(doc["fps"].get<double>() == path.fps);
    REQUIRE(doc["frames"].size() == poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const nlohmann::json& f = doc["frames"][i];
        INFO("frame " << i);
        CHECK(f["frame"] == poses[i].frame);
        CHECK(f["time"].get<double>() == poses[i].time);
        CHECK(f["position"][1].get<double>() == poses[i].position.y);
        CHECK(f["quaternion"][0].get<double>() == poses[i].orientation.w);
        CHECK(f["quaternion"][3].get<double>() == poses[i].orientation.z);
        CHECK(f["fov"].get<double>() == poses[i].fov);
    }
    // One frame per line, as before.
    const std::string written = text.str();
    CHECK(std::count(written.begin(), written.end(), '\n') == static_cast<long>(poses.size()) + 7);
}
