#include "blender/camera_import.h"

#include <sstream>

#include <nlohmann/json.hpp>

#include "blender/blender_scripts.h"
#include "core/error.h"

namespace flypath::blender {
namespace {

// A record's text, a JSON string from `start` on (the script writes names that way, so
// that no name can start a record of its own).
std::string jsonText(const std::string& line, std::size_t start) {
    try {
        const nlohmann::json value = nlohmann::json::parse(line.substr(start));
        if (value.is_string())
            return value.get<std::string>();
    } catch (const nlohmann::json::exception&) {
    }
    throw InternalError("malformed text in Blender's camera dump: " + line);
}

}  // namespace

std::string cameraReaderScript() {
    return std::string(readCameraPython());
}

CameraDump parseCameraDump(const std::string& text) {
    CameraDump dump;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string record;
        in >> record;
        if (record.empty())
            continue;
        if (record == "error") {
            dump.error = jsonText(line, 6);
            return dump;
        }
        if (record == "note") {
            dump.notes.push_back(jsonText(line, 5));
        } else if (record == "name") {
            dump.camera = jsonText(line, 5);
        } else if (record == "scene") {
            in >> dump.fps >> dump.width >> dump.height;
        } else if (record == "camera") {
            std::string how;
            in >> dump.rotationMode >> how;
            dump.worldOnly = how == "world";
        } else if (record == "interpolation") {
            in >> dump.locationKeys >> dump.rotationKeys >> dump.lensKeys;
        } else if (record == "key") {
            CameraDump::Key k;
            in >> k.frame >> k.location.x >> k.location.y >> k.location.z >> k.rotation[0] >>
                k.rotation[1] >> k.rotation[2] >> k.rotation[3] >> k.fov;
            dump.keys.push_back(k);
        } else if (record == "frame") {
            CameraDump::Frame f;
            in >> f.frame >> f.location.x >> f.location.y >> f.location.z;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    in >> f.rotation[c][r];
            in >> f.fov;
            dump.frames.push_back(f);
        } else {
            throw InternalError("unknown record in Blender's camera dump: " + line);
        }
        if (in.fail())
            throw InternalError("malformed line in Blender's camera dump: " + line);
    }
    return dump;
}

}  // namespace flypath::blender
