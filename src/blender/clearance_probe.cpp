#include "blender/clearance_probe.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "blender/blender_scripts.h"
#include "blender/camera_frames.h"
#include "core/error.h"
#include "core/json_text.h"
#include "path/clearance_fan.h"

namespace flypath::blender {

namespace {

using nlohmann::ordered_json;

ordered_json vector(const Vec3& v) {
    return ordered_json::array({v.x, v.y, v.z});
}

[[noreturn]] void malformed(const std::string& line, const std::string& why) {
    throw InternalError("malformed line in Blender's clearance results (" + why + "): " + line);
}

int hexDigit(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

std::string fromHex(const std::string& hex, const std::string& line) {
    if (hex.size() % 2 != 0)
        malformed(line, "an odd number of hex digits");
    std::string bytes;
    for (std::size_t i = 0; i < hex.size(); i += 2) {
        const int high = hexDigit(hex[i]), low = hexDigit(hex[i + 1]);
        if (high < 0 || low < 0)
            malformed(line, "not hex");
        bytes += static_cast<char>(high * 16 + low);
    }
    return bytes;
}

BlenderProbeResult resultOf(const nlohmann::json& record, const std::string& line) {
    if (!record.is_object() || record.size() != 4 || !record.contains("index") ||
        !record.contains("distance") || !record.contains("inside") || !record.contains("object"))
        malformed(line, "not a result");
    const nlohmann::json &index = record["index"], &distance = record["distance"];
    if (!index.is_number_unsigned() || !record["inside"].is_boolean() ||
        !record["object"].is_string() || !(distance.is_null() || distance.is_number()))
        malformed(line, "a field of the wrong type");
    BlenderProbeResult r;
    r.index = index.get<std::size_t>();
    r.distance =
        distance.is_null() ? std::numeric_limits<double>::infinity() : distance.get<double>();
    if (!(r.distance >= 0.0))
        malformed(line, "a negative distance");
    r.inside = record["inside"].get<bool>();
    r.object = fromHex(record["object"].get<std::string>(), line);
    return r;
}

}  // namespace

std::string clearanceProbeScript() {
    return std::string(clearanceProbePython());
}

std::string clearanceProbeInput(const std::vector<ClearancePoint>& points) {
    ordered_json probes;
    ordered_json directions = ordered_json::array();
    for (const Vec3& d : probeDirections(kProbeDirections))
        directions.push_back(vector(toBlenderPoint(d)));
    probes["directions"] = directions;
    probes["refine"] = {{"first_step_radians", radians(kRefineFirstStepDegrees)},
                        {"least_step_radians", kRefineLeastStepRadians},
                        {"rounds", kRefineMaxRounds},
                        {"up_limit", kRefineUpLimit},
                        {"up", vector(toBlenderPoint(Vec3(0.0, 1.0, 0.0)))},
                        {"right", vector(toBlenderPoint(Vec3(1.0, 0.0, 0.0)))}};
    ordered_json list = ordered_json::array();
    for (const ClearancePoint& p : points) {
        const double whole = std::floor(p.frame);
        list.push_back({{"index", p.index},
                        {"frame", static_cast<long long>(whole)},
                        {"subframe", p.frame - whole},
                        {"position", vector(toBlenderPoint(p.position))}});
    }
    probes["points"] = list;
    return dumpJson(probes) + "\n";
}

BlenderProbeResults parseClearanceResults(const std::string& text) {
    BlenderProbeResults parsed;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        nlohmann::json record;
        try {
            record = nlohmann::json::parse(line);
        } catch (const nlohmann::json::exception&) {
            malformed(line, "not JSON");
        }
        if (record.is_object() && record.size() == 1 && record.contains("error") &&
            record["error"].is_string()) {
            parsed.error = record["error"].get<std::string>();
            return parsed;
        }
        parsed.results.push_back(resultOf(record, line));
    }
    return parsed;
}

}  // namespace flypath::blender
