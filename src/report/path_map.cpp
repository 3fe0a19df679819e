#include "report/path_map.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

#include "core/error.h"
#include "path/sampling.h"
#include "rotation/quaternion.h"

namespace flypath {

PlotSpec pathMapPlot(const CameraPath& path, const std::vector<OrientationMode>& modes) {
    PlotSpec spec;
    spec.title = "Camera path from above";
    spec.xLabel = "x (east)";
    spec.yLabel = "z (north)";
    spec.yIncludesZero = false;
    spec.equalAspect = true;
    spec.width = 800;
    spec.height = 640;

    const std::vector<Pose> poses = sampleTrack(path, modes.empty() ? path.orientation : modes[0]);
    PlotCurve positions;
    positions.name = "camera position";
    positions.colour = {0.35f, 0.35f, 0.35f};
    for (const Pose& p : poses) {
        positions.x.push_back(p.position.x);
        positions.y.push_back(p.position.z);
    }
    const auto [xMin, xMax] = std::minmax_element(positions.x.begin(), positions.x.end());
    const auto [zMin, zMax] = std::minmax_element(positions.y.begin(), positions.y.end());
    const double extent = std::max(*xMax - *xMin, *zMax - *zMin);
    spec.curves.push_back(std::move(positions));
    // A camera that stays put still gets ticks of a readable length.
    const double tick = kMapTickLength * std::max(extent, 2.0);

    const std::size_t every =
        std::max<std::size_t>(1, poses.size() / static_cast<std::size_t>(kMapTicksPerMode));
    for (std::size_t m = 0; m < modes.size(); ++m) {
        PlotSegments ticks;
        ticks.name = std::string(toString(modes[m])) + " view";
        ticks.colour = curveColour(static_cast<int>(m));
        ticks.thickness = m == 0 ? 3 : 2;
        const std::vector<Pose> track = sampleTrack(path, modes[m]);
        for (std::size_t i = 0; i < track.size(); i += every) {
            const Vec3 forward = rotate(track[i].orientation, Vec3(0, 0, 1));
            const Vec3& p = track[i].position;
            ticks.segments.push_back({p.x, p.z, p.x + tick * forward.x, p.z + tick * forward.z});
        }
        spec.segmentSets.push_back(std::move(ticks));
    }
    // Keys at one place (a closed path's seam) share one mark: "0/8".
    for (std::size_t k = 0; k < path.keys.size(); ++k) {
        const Vec3& p = path.keys[k].position;
        bool shared = false;
        for (PlotPoint& mark : spec.points) {
            if (std::abs(mark.x - p.x) <= 1e-9 * std::max(1.0, extent) &&
                std::abs(mark.y - p.z) <= 1e-9 * std::max(1.0, extent)) {
                mark.label += "/" + std::to_string(k);
                shared = true;
                break;
            }
        }
        if (!shared)
            spec.points.push_back({p.x, p.z, std::to_string(k)});
    }
    spec.pointName = "keys (numbered)";
    return spec;
}

void writePathMap(const CameraPath& path, const std::vector<OrientationMode>& modes,
                  const std::filesystem::path& file) {
    if (file.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
        if (ec) {
            throw Error(ExitCode::IoError,
                        "cannot create " + file.parent_path().string() + ": " + ec.message());
        }
    }
    writePlot(pathMapPlot(path, modes), file);
}

}  // namespace flypath
