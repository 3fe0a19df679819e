#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/farm_settings.h"

using namespace flypath;
namespace fs = std::filesystem;

namespace {

fs::path freshOutDir(const std::string& name) {
    const fs::path dir = fs::path(FLYPATH_TEST_OUTPUT_DIR) / "farm_settings" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "farm");
    return dir;
}

}  // namespace

TEST_CASE("farm settings keep the renderer and Blender's options", "[farm]") {
    const fs::path outDir = freshOutDir("blender");
    FarmSettings written;
    written.pathFile = "/shared/paths/shot.yaml";
    written.orientation = OrientationMode::Slerp;
    written.frames = "0-99x2";
    written.size = "64x48";
    written.quality = RenderQuality::Final;
    written.renderer = Renderer::Blender;
    written.blender.program = "/opt/blender 3.4/blender";
    written.blender.engine = BlenderEngine::Eevee;
    written.blender.samples = 4;
    written.chunkSize = 12;
    writeFarmSettings(outDir, written);

    const std::optional<FarmSettings> read = readFarmSettings(outDir);
    REQUIRE(read);
    CHECK(read->pathFile == written.pathFile);
    CHECK(read->orientation == written.orientation);
    CHECK(read->frames == written.frames);
    CHECK(read->size == written.size);
    CHECK(read->quality == written.quality);
    CHECK(read->renderer == Renderer::Blender);
    CHECK(read->blender.program == written.blender.program);
    CHECK(read->blender.engine == BlenderEngine::Eevee);
    CHECK(read->blender.samples == 4);
    CHECK(read->chunkSize == 12);
}

TEST_CASE("farm settings of an older flypath read with render's defaults", "[farm]") {
    const fs::path outDir = freshOutDir("older");
    writeFileAtomically(farmSettingsFile(outDir),
                        "flypath_farm: 1\npath: \"/p.yaml\"\npovray: \"povray\"\nchunk_size: 3\n");
    const std::optional<FarmSettings> read = readFarmSettings(outDir);
    REQUIRE(read);
    const BlenderRenderOptions defaults;
    CHECK_FALSE(read->renderer);
    CHECK(read->blender.program == defaults.program);
    CHECK(read->blender.engine == defaults.engine);
    CHECK(read->blender.samples == defaults.samples);
}

TEST_CASE("damaged Blender settings name the file", "[farm]") {
    const fs::path outDir = freshOutDir("damaged");
    for (const std::string field : {"renderer: mitsuba", "engine: luxcore", "samples: 0"}) {
        writeFileAtomically(farmSettingsFile(outDir),
                            "flypath_farm: 1\npath: \"/p.yaml\"\n" + field + "\n");
        try {
            readFarmSettings(outDir);
            FAIL("read " << field);
        } catch (const Error& e) {
            CHECK(e.code() == ExitCode::IoError);
            CHECK_THAT(e.what(), Catch::Contains(farmSettingsFile(outDir).string()));
        }
    }
}
