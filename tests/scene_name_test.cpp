// Scene names that reach POV-Ray: a path file never injects SDL through the
// scene's file name, and a name POV-Ray cannot include is an error at the
// `scene:` field (path/scene_name.h, pov/scene_writer.h).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "image/frame_sequence.h"
#include "path/path_file.h"
#include "path/scene_name.h"
#include "path_test_support.h"
#include "pov/scene_writer.h"
#include "render/render_runner.h"
#include "render/renderer.h"
#include "render_test_support.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

// A scene file name that, pasted into `#include "..."` as it is, closes the
// string and runs SDL: it writes owned.txt into POV-Ray's working folder.
const std::string kInjecting =
    "x\" #fopen F \"owned.txt\" write #write (F, \"x\") #fclose F #include \"tiny.pov";

std::string sceneBody() {
    return "#include \"tiny_parts.inc\"\n";
}

PathLoadResult loadWithScene(const fs::path& dir, const std::string& yamlScene) {
    std::ostringstream text;
    text << "scene: " << yamlScene << "\n"
         << "keys:\n"
         << "  - {time: 0, position: [0, 1, -6], look_at: [0, 0, 0]}\n"
         << "  - {time: 1, position: [1, 1, -6], look_at: [0, 0, 0]}\n";
    return parsePathText(text.str(), dir / "p.yaml");
}

}  // namespace

TEST_CASE("the include name is an SDL string: quotes escaped, the rest as written", "[pov]") {
    CHECK(sdlIncludeName("gallery.pov") == "\"gallery.pov\"");
    CHECK(sdlIncludeName("a\"b.pov") == "\"a\\\"b.pov\"");
    CHECK(sdlIncludeName("a#b $(id) 'c'.pov") == "\"a#b $(id) 'c'.pov\"");
    CHECK(sdlIncludeName("a\\b.pov") == "\"a\\b.pov\"");  // a lone backslash is kept
    // A name that would close the string stays inside it: the only quotes
    // not escaped are the two that delimit it.
    const std::string literal = sdlIncludeName(kInjecting);
    std::vector<size_t> delimiters;
    for (size_t i = 0; i < literal.size(); ++i) {
        if (literal[i] == '"' && (i == 0 || literal[i - 1] != '\\'))
            delimiters.push_back(i);
    }
    CHECK(delimiters == std::vector<size_t>{0, literal.size() - 1});
}

TEST_CASE("names POV-Ray cannot include are refused before a scene is written", "[pov]") {
    const std::vector<std::string> names = {"\xc3\xa9t\xc3\xa9.pov", "a\nb.pov", "a\\\"b.pov",
                                            "a\\", "a\x7f.pov"};
    for (const std::string& name : names) {
        INFO(withVisibleControls(name));
        CHECK_FALSE(sceneFileNameProblem(name).empty());
        CHECK_THROWS_AS(sdlIncludeName(name), Error);
    }
    CHECK_THAT(sceneFileNameProblem("\xc3\xa9.pov"), Catch::Contains("not ASCII"));
    CHECK_THAT(sceneFileNameProblem("a\nb.pov"), Catch::Contains("control character (byte 10)"));
    CHECK(withVisibleControls("a\nb") == "a\\x0ab");
}

TEST_CASE("check: a scene name POV-Ray cannot include is an error at the scene field", "[yaml]") {
    const fs::path dir = test::freshOutputDir("scene_name_test/check");
    for (const char* name : {"\xc3\xa9t\xc3\xa9.pov", "a\nb.pov", "a\\\"b.pov"})
        std::ofstream(dir / name) << sceneBody();
    std::ofstream(dir / kInjecting) << sceneBody();

    SECTION("non-ASCII") {
        const PathLoadResult r = loadWithScene(dir, "\"\xc3\xa9t\xc3\xa9.pov\"");
        REQUIRE_ERROR_AT(r, 1, 8,
                         "scene file '\xc3\xa9t\xc3\xa9.pov' cannot be included by POV-Ray: its "
                         "name is not ASCII");
    }
    SECTION("a newline, shown as \\x0a") {
        const PathLoadResult r = loadWithScene(dir, "\"a\\nb.pov\"");
        REQUIRE_ERROR_AT(r, 1, 8, "scene file 'a\\x0ab.pov' cannot be included by POV-Ray");
    }
    SECTION("a backslash before a quote") {
        const PathLoadResult r = loadWithScene(dir, "'a\\\"b.pov'");
        REQUIRE_ERROR_AT(r, 1, 8, "a backslash before a quote");
    }
    SECTION("quotes, # and SDL directives are fine: they stay in the string") {
        const PathLoadResult r = loadWithScene(dir, "'" + kInjecting + "'");
        INFO(test::dump(r.diagnostics));
        CHECK(r.diagnostics.empty());
    }
}

TEST_CASE("a scene whose name holds quotes and SDL directives renders and runs none of it",
          "[render][povray]") {
    FLYPATH_SKIP_WITHOUT_POVRAY();
    const fs::path dir = test::freshOutputDir("scene_name_test/render");
    const fs::path scenes = dir / "scenes";
    fs::create_directories(scenes);
    test::copyRenderData("tiny_parts.inc", scenes);
    test::copyRenderData("tiny.pov", scenes);
    fs::copy_file(scenes / "tiny.pov", scenes / kInjecting);
    // The injected code would include tiny.pov and write owned.txt.
    CameraPath path = test::tinyPath(scenes / kInjecting);
    RenderOptions options;
    options.progress = ProgressStyle::Quiet;
    options.frameCheck = imageReadsBack;
    std::ostringstream out;
    std::ostringstream err;
    const RenderReport report =
        renderPath({Renderer::Povray}, path, test::tinyPoses(1), dir / "out", options, out, err);
    INFO(err.str());
    CHECK(report.summaryLine() == "rendered 1, skipped 0, failed 0");
    CHECK_FALSE(fs::exists(dir / "out" / "owned.txt"));
    CHECK(tryReadWholeFile(dir / "out" / "pov" / "frame_0000.pov")
              .value_or("")
              .find("#include \"x\\\" #fopen F \\\"owned.txt\\\"") != std::string::npos);
}
