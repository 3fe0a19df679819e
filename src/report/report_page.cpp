#include "report/report_page.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/quoting.h"

namespace flypath {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// x, y, z as floats: the page draws them, and 7 digits keep a 5,000-frame
/// report's data small.
json xyz(const Vec3& v) {
    return json::array({static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
}

json summaryJson(const std::vector<ModeSummary>& summary) {
    json rows = json::array();
    for (const ModeSummary& s : summary) {
        rows.push_back({{"mode", s.name},
                        {"peak_angular_speed_deg_s", s.peakSpeed},
                        {"peak_speed_frame", s.peakSpeedFrame},
                        {"peak_angular_acceleration_deg_s2", s.peakAcceleration},
                        {"peak_acceleration_frame", s.peakAccelerationFrame},
                        {"total_rotation_deg", s.totalRotation},
                        {"max_deviation_deg", s.maxDeviation},
                        {"max_deviation_frame", s.maxDeviationFrame}});
        if (s.screenSpeed) {
            rows.back()["peak_screen_widths_per_s"] = s.screenSpeed->widthsPerSecond;
            rows.back()["peak_screen_px_per_frame"] = s.screenSpeed->pixelsPerFrame;
            rows.back()["judder_limit_widths_per_s"] = s.screenSpeed->limitWidthsPerSecond;
        }
    }
    return rows;
}

/// The map's data: the camera's x and z per frame, and per mode the x and z of
/// its view direction (a unit vector's, so shorter when the camera looks up or
/// down).
json mapJson(const ReportPage& page) {
    json x = json::array(), z = json::array();
    for (const Vec3& p : page.positions) {
        x.push_back(static_cast<float>(p.x));
        z.push_back(static_cast<float>(p.z));
    }
    json modes = json::array();
    for (const ReportPageMode& m : page.modes) {
        json dx = json::array(), dz = json::array();
        for (const Vec3& f : m.forward) {
            dx.push_back(static_cast<float>(f.x));
            dz.push_back(static_cast<float>(f.z));
        }
        modes.push_back({{"name", m.name}, {"dx", std::move(dx)}, {"dz", std::move(dz)}});
    }
    return {{"x", std::move(x)}, {"z", std::move(z)}, {"modes", std::move(modes)}};
}

/// Per probed point its time, x and z (for the map), distance (null where no ray met a
/// surface) and whether it is inside an object; the limit.
json clearanceJson(const ClearanceCurve& curve) {
    json time = json::array(), distance = json::array(), inside = json::array();
    json x = json::array(), z = json::array();
    for (const ClearanceSample& s : curve.samples) {
        time.push_back(s.point.time);
        x.push_back(static_cast<float>(s.point.position.x));
        z.push_back(static_cast<float>(s.point.position.z));
        distance.push_back(std::isfinite(s.distance) ? json(static_cast<float>(s.distance))
                                                     : json(nullptr));
        inside.push_back(s.inside);
    }
    return {{"limit", curve.limit},
            {"steps", curve.steps},
            {"time", std::move(time)},
            {"distance", std::move(distance)},
            {"inside", std::move(inside)},
            {"x", std::move(x)},
            {"z", std::move(z)}};
}

std::string replaceAll(std::string text, std::string_view from, std::string_view to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

}  // namespace

std::string relativeUrl(const fs::path& from, const fs::path& to, bool folder) {
    const fs::path relative = to.lexically_normal().lexically_relative(from.lexically_normal());
    std::string url = relative.generic_string();
    if (url == ".")
        url.clear();
    if (folder && !url.empty() && url.back() != '/')
        url += '/';
    return url;
}

std::string reportPageJson(const ReportPage& page) {
    json modes = json::array();
    for (std::size_t i = 0; i < page.modes.size(); ++i) {
        const ReportPageMode& m = page.modes[i];
        json mode = {{"name", m.name}, {"frames", m.framesUrl}};
        if (!m.heatmapUrl.empty()) {
            mode["heatmap"] = m.heatmapUrl;
            mode["heatmap_label"] = m.heatmapLabel;
        }
        if (i < page.modeBanks.size() && !page.modeBanks[i].empty()) {
            json bank = json::array();
            for (double b : page.modeBanks[i])
                bank.push_back(static_cast<float>(b));
            mode["bank"] = std::move(bank);
        }
        modes.push_back(std::move(mode));
    }
    json keys = json::array();
    for (std::size_t i = 0; i < page.keyTimes.size(); ++i) {
        keys.push_back({{"time", page.keyTimes[i]}, {"position", xyz(page.keyPositions.at(i))}});
    }
    json links = json::array();
    for (const ReportLink& l : page.links)
        links.push_back({{"label", l.label}, {"href", l.href}});

    json data = {{"flypath_report", 1},
                 {"title", page.title},
                 {"path_file", page.pathFileName},
                 {"path_text", page.pathText},
                 {"check_text", page.checkText},
                 {"fps", page.fps},
                 {"start_time", page.startTime},
                 {"width", page.width},
                 {"height", page.height},
                 {"frames", page.frames},
                 {"frame_files", page.frameFiles},
                 {"rendered", page.rendered},
                 {"not_rendered_note", page.notRenderedNote},
                 {"key_times", page.keyTimes},
                 {"keys", std::move(keys)},
                 {"modes", std::move(modes)},
                 {"map", mapJson(page)},
                 {"summary", summaryJson(page.summary)},
                 {"motion_csv", page.motionCsv},
                 {"links", std::move(links)}};
    if (page.renderedFrames)
        data["rendered_frames"] = *page.renderedFrames;
    if (page.clearance)
        data["clearance"] = clearanceJson(*page.clearance);
    // A path file is not always UTF-8: a stray byte becomes U+FFFD rather than
    // an exception.
    return data.dump(-1, ' ', false, json::error_handler_t::replace);
}

void writeReportPage(const ReportPage& page, const fs::path& pageFile, const fs::path& assetsDir) {
    const std::string assetsUrl = relativeUrl(pageFile.parent_path(), assetsDir, true);
    std::string html(reportPageHtml());
    html = replaceAll(std::move(html), "@TITLE@", htmlEscaped(std::string(page.title)));
    html = replaceAll(std::move(html), "@ASSETS@", htmlEscaped(std::string(assetsUrl)));
    writeFileAtomically(assetsDir / ReportPageFiles::script, std::string(reportPageScript()));
    writeFileAtomically(assetsDir / ReportPageFiles::style, std::string(reportPageStyle()));
    writeFileAtomically(assetsDir / ReportPageFiles::data,
                        "flypathReport(" + reportPageJson(page) + ");\n");
    // The page last: once it is there, everything it loads is.
    writeFileAtomically(pageFile, html);
}

}  // namespace flypath
