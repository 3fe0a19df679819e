#include "render/farm_settings.h"

#include <system_error>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/quoting.h"

namespace flypath {

namespace fs = std::filesystem;

fs::path farmDir(const fs::path& outDir) {
    return outDir / "farm";
}

fs::path farmSettingsFile(const fs::path& outDir) {
    return farmDir(outDir) / "render.yaml";
}

void writeFarmSettings(const fs::path& outDir, const FarmSettings& settings) {
    // YAML holds Unicode text only: a name that is not UTF-8 would make a file that no YAML
    // reader (nor flypath status on another machine) reads back as the same bytes.
    for (const auto& [what, name] :
         {std::pair<const char*, std::string>{"the path file", settings.pathFile.string()},
          {"the povray program", settings.povray},
          {"the blender program", settings.blender.program}}) {
        if (!isUtf8(name)) {
            throw Error(ExitCode::BadInput, std::string(what) + " " + pythonString(name) +
                                                " is not UTF-8, which farm/render.yaml (YAML) "
                                                "cannot hold");
        }
    }
    YAML::Emitter yaml;
    yaml << YAML::Comment("Written by flypath farm: what this OUTDIR renders (flypath status)");
    yaml << YAML::BeginMap;
    yaml << YAML::Key << "flypath_farm" << YAML::Value << 1;
    yaml << YAML::Key << "path" << YAML::Value << YAML::DoubleQuoted << settings.pathFile.string();
    if (settings.orientation) {
        yaml << YAML::Key << "orientation" << YAML::Value
             << std::string(orientationModeNames().nameOf(*settings.orientation));
    }
    yaml << YAML::Key << "frames" << YAML::Value << YAML::DoubleQuoted << settings.frames;
    yaml << YAML::Key << "size" << YAML::Value << YAML::DoubleQuoted << settings.size;
    yaml << YAML::Key << "quality" << YAML::Value
         << std::string(renderQualityNames().nameOf(settings.quality));
    yaml << YAML::Key << "povray" << YAML::Value << YAML::DoubleQuoted << settings.povray;
    if (settings.renderer) {
        yaml << YAML::Key << "renderer" << YAML::Value
             << std::string(rendererNames().nameOf(*settings.renderer));
    }
    yaml << YAML::Key << "blender" << YAML::Value << YAML::DoubleQuoted << settings.blender.program;
    yaml << YAML::Key << "engine" << YAML::Value
         << std::string(blenderEngineNames().nameOf(settings.blender.engine));
    yaml << YAML::Key << "samples" << YAML::Value << settings.blender.samples;
    yaml << YAML::Key << "chunk_size" << YAML::Value << settings.chunkSize;
    yaml << YAML::EndMap;
    writeFileAtomically(farmSettingsFile(outDir), std::string(yaml.c_str()) + "\n");
}

std::optional<FarmSettings> readFarmSettings(const fs::path& outDir) {
    const fs::path file = farmSettingsFile(outDir);
    std::error_code ec;
    if (!fs::exists(file, ec))
        return std::nullopt;
    const std::string what = "'" + file.string() + "' is not a flypath farm settings file";
    try {
        // A file in OUTDIR, which others may write: a few lines, never a FIFO waited on.
        constexpr std::uintmax_t kMaxFarmSettingsBytes = 1024 * 1024;
        const YAML::Node root = YAML::Load(readWholeFile(file, kMaxFarmSettingsBytes));
        if (!root.IsMap() || !root["flypath_farm"] || root["flypath_farm"].as<int>() != 1 ||
            !root["path"]) {
            throw Error(ExitCode::IoError, what);
        }
        FarmSettings settings;
        settings.pathFile = root["path"].as<std::string>();
        if (root["orientation"]) {
            settings.orientation =
                orientationModeNames().parse(root["orientation"].as<std::string>());
            if (!settings.orientation)
                throw Error(ExitCode::IoError, what + ": unknown orientation");
        }
        settings.frames = root["frames"] ? root["frames"].as<std::string>() : "";
        settings.size = root["size"] ? root["size"].as<std::string>() : "";
        if (root["quality"]) {
            const auto quality = renderQualityNames().parse(root["quality"].as<std::string>());
            if (!quality)
                throw Error(ExitCode::IoError, what + ": unknown quality");
            settings.quality = *quality;
        }
        settings.povray = root["povray"] ? root["povray"].as<std::string>() : "povray";
        if (root["renderer"]) {
            settings.renderer = rendererNames().parse(root["renderer"].as<std::string>());
            if (!settings.renderer)
                throw Error(ExitCode::IoError, what + ": unknown renderer");
        }
        if (root["blender"])
            settings.blender.program = root["blender"].as<std::string>();
        if (root["engine"]) {
            const auto engine = blenderEngineNames().parse(root["engine"].as<std::string>());
            if (!engine)
                throw Error(ExitCode::IoError, what + ": unknown engine");
            settings.blender.engine = *engine;
        }
        if (root["samples"])
            settings.blender.samples = root["samples"].as<int>();
        if (settings.blender.samples < 1)
            throw Error(ExitCode::IoError, what + ": samples must be 1 or more");
        settings.chunkSize = root["chunk_size"] ? root["chunk_size"].as<int>() : 1;
        if (settings.chunkSize < 1)
            throw Error(ExitCode::IoError, what + ": chunk_size must be 1 or more");
        return settings;
    } catch (const YAML::Exception& e) {
        throw Error(ExitCode::IoError, what + ": " + e.what());
    }
}

}  // namespace flypath
