#include "report/path_map.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"
#include "core/number_format.h"
#include "image/frame_sequence.h"
#include "path/sampling.h"
#include "report/clearance_plot.h"
#include "rotation/quaternion.h"

namespace flypath {

namespace {

/// The path's stretches closer than the limit, as map segments between consecutive
/// probed points that are both below it.
PlotSegments tooClose(const ClearanceCurve& clearance) {
    PlotSegments close;
    close.name = "closer than " + shortNumber(clearance.limit);
    close.colour = curveColour(3);
    close.thickness = 6;
    const auto below = [&](const ClearanceSample& s) {
        return s.inside || s.distance < clearance.limit;
    };
    const std::vector<ClearanceSample>& samples = clearance.samples;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!below(samples[i]))
            continue;
        const Vec3& p = samples[i].point.position;
        const Vec3& q =
            i + 1 < samples.size() && below(samples[i + 1]) ? samples[i + 1].point.position : p;
        close.segments.push_back({p.x, p.z, q.x, q.z});
    }
    return close;
}

}  // namespace

PlotSpec pathMapPlot(const CameraPath& path, const std::vector<OrientationMode>& modes,
                     const ClearanceCurve* clearance) {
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
    if (clearance != nullptr)
        spec.segmentSets.push_back(tooClose(*clearance));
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
                  const std::filesystem::path& file, const ClearanceCurve* clearance) {
    if (file.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
        if (ec) {
            throw Error(ExitCode::IoError,
                        "cannot create " + file.parent_path().string() + ": " + ec.message());
        }
    }
    if (clearance == nullptr) {
        writePlot(pathMapPlot(path, modes), file);
        return;
    }
    const OIIO::ImageBuf map = renderPlot(pathMapPlot(path, modes, clearance));
    PlotSpec curveSpec = clearancePlot(*clearance, PathSampler(path, path.orientation).keyTimes());
    curveSpec.width = map.spec().width;
    const OIIO::ImageBuf curve = renderPlot(curveSpec);
    OIIO::ImageSpec both(map.spec().width, map.spec().height + curve.spec().height,
                         map.spec().nchannels, OIIO::TypeDesc::UINT8);
    OIIO::ImageBuf image(both);
    if (!OIIO::ImageBufAlgo::paste(image, 0, 0, 0, 0, map) ||
        !OIIO::ImageBufAlgo::paste(image, 0, map.spec().height, 0, 0, curve)) {
        throw Error(ExitCode::IoError,
                    "cannot compose the map of " + file.string() + ": " + image.geterror());
    }
    writeImageAtomically(image, file);
}

}  // namespace flypath
