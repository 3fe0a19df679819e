#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "render/povray/povray.h"

using namespace flypath;

TEST_CASE("POV-Ray's error messages are found in its log and unwrapped", "[render]") {
    // As POV-Ray 3.7 prints them: soft wraps at a space, hard wraps inside a
    // long file name after exactly 80 columns.
    const std::string log =
        "povray: cannot open the user configuration file /root/.povray/3.7/povray.conf: No "
        "such file or directory\n"
        "==== [Parsing...] ==========================================================\n"
        "File 'pov/frame_0000.pov' line 4: Parser Warning: More than one camera in scene.\n"
        " Ignoring previous camera(s).\n"
        "File '/work/wt-render/build/release/tests/output/cli_render/syntax-error/broken.\n"
        "pov' line 5: Parse Error: Expected 'object or directive', undeclared identifier\n"
        " 'this_is_not_sdl' found instead\n"
        "Fatal error in parser: Cannot parse input.\n"
        "Render failed\n";
    const auto lines = povrayErrorLines(log);
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] ==
          "File '/work/wt-render/build/release/tests/output/cli_render/syntax-error/broken.pov' "
          "line 5: Parse Error: Expected 'object or directive', undeclared identifier "
          "'this_is_not_sdl' found instead");
    CHECK(lines[1] == "Fatal error in parser: Cannot parse input.");
    CHECK(lines[2] == "Render failed");
    CHECK(povrayIoRefusal(log).empty());
}

TEST_CASE("an I/O restriction refusal becomes a message naming the file", "[render]") {
    const std::string log =
        "povray: reading from '/srv/scenes/city.pov' is not permitted; check the configuration "
        "in '/etc/povray/3.7/povray.conf'\n";
    const std::string refusal = povrayIoRefusal(log);
    CHECK_THAT(refusal, Catch::Contains("/srv/scenes/city.pov"));
    CHECK_THAT(refusal, Catch::Contains("povray.conf"));
    CHECK(povrayBlamesScene(log));
}

TEST_CASE("a failure with no parse error is not the scene's, the log's end is quoted", "[render]") {
    CHECK(povrayBlamesScene("File 'pov/frame_0000.pov' line 5: Parse Error: Expected 'object'\n"));
    // vfeSession::Initialize's message when its worker thread is slow to start.
    const std::string log =
        "povray: cannot open the user configuration file /root/.povray/3.7/povray.conf\n"
        "\n"
        "Timed out waiting for worker thread startup\n"
        "  \n";
    CHECK_FALSE(povrayBlamesScene(log));
    CHECK(povrayErrorLines(log) ==
          std::vector<std::string>{"Timed out waiting for worker thread startup"});
    CHECK(lastLogLines(log, 1) == std::vector<std::string>{"Timed out waiting for worker thread "
                                                           "startup"});
    CHECK(lastLogLines(log) ==
          std::vector<std::string>{
              "povray: cannot open the user configuration file /root/.povray/3.7/povray.conf",
              "Timed out waiting for worker thread startup"});
    CHECK(lastLogLines("").empty());
    CHECK(lastLogLines("one line without a newline") ==
          std::vector<std::string>{"one line without a newline"});
}

TEST_CASE("povray's command line for one frame", "[render]") {
    PovrayFrameCommand command;
    command.sceneFile = "pov/frame_0003.pov";
    command.outputFile = "frames/frame_0003.png";
    command.includeDir = "/scenes";
    command.width = 64;
    command.height = 48;
    command.time = 0.125;
    command.threads = 2;
    CHECK(povrayArguments(command) ==
          std::vector<std::string>{"-D", "+Ipov/frame_0003.pov", "+Oframes/frame_0003.png", "+FN",
                                   "+W64", "+H48", "-A", "+K0.125", "+L/scenes", "+WT2"});
    command.quality = RenderQuality::Final;
    const auto options = povrayImageOptions(command);
    CHECK(std::find(options.begin(), options.end(), "+A0.3") != options.end());
    CHECK(std::find(options.begin(), options.end(), "+WT2") == options.end());  // not hashed
    // A location, not hashed: the scene's files are, by content and relative name.
    CHECK(std::find(options.begin(), options.end(), "+L/scenes") == options.end());
}
