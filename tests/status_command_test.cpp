// flypath status: what an OUTDIR holds against what its path would render now.
// The end-to-end cases (farm folders, stale frames, chunks) are farm_test.sh's.

#include <filesystem>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands/status_command.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

TEST_CASE("status --json is valid JSON whatever bytes the folder's name has", "[status][json]") {
    // issue 15: JSON written with its own escaping let a \xff byte out raw.
    const fs::path dir = test::freshOutputDir("status_json");
    StatusCommandOptions options;
    // A quote, a backslash, a control character and a byte that is not UTF-8.
    options.outDir = dir / "a \"b\" \\c\td\xff";
    options.pathFile = fs::path(FLYPATH_TEST_DATA_DIR) / "render" / "tiny.yaml";
    options.json = true;
    std::ostringstream out, err;
    CHECK(runStatus(options, out, err) == 1);  // nothing rendered
    INFO(out.str() << err.str());
    const nlohmann::json doc = nlohmann::json::parse(out.str());  // throws on invalid JSON
    CHECK(doc["outdir"] == (dir / "a \"b\" \\c\td\xEF\xBF\xBD").string());  // U+FFFD for \xff
    CHECK(doc["complete"] == false);
    CHECK(doc["selected"] == 10);
    CHECK(doc["missing_frames"].size() == 10);
    // The layout scripts grep stays: lists on one line.
    CHECK(out.str().find("\"missing_frames\": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]") !=
          std::string::npos);
}
