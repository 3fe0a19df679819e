#include "export/camera_export.h"

#include <algorithm>

#include "core/number_format.h"

namespace flypath {

double fovRange(const std::vector<Pose>& poses) {
    const auto [low, high] = std::minmax_element(
        poses.begin(), poses.end(), [](const Pose& a, const Pose& b) { return a.fov < b.fov; });
    return poses.empty() ? 0.0 : high->fov - low->fov;
}

std::string exportNumber(double value) {
    return exactNumber(value, "an exported camera", NegativeZero::AsZero);
}

}  // namespace flypath
