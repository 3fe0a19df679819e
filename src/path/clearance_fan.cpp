#include "path/clearance_fan.h"

#include <algorithm>
#include <cmath>

namespace flypath {

std::vector<Vec3> probeDirections(int count) {
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    std::vector<Vec3> directions;
    directions.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double y = 1.0 - (2.0 * i + 1.0) / count;
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double phi = golden * i;
        directions.emplace_back(r * std::cos(phi), y, r * std::sin(phi));
    }
    return directions;
}

double probeCoveringAngleDegrees(const std::vector<Vec3>& directions, int samples) {
    double worst = 0.0;
    for (const Vec3& d : probeDirections(samples)) {
        double best = -1.0;
        for (const Vec3& ray : directions)
            best = std::max(best, glm::dot(d, ray));
        worst = std::max(worst, std::acos(std::min(1.0, best)));
    }
    return degrees(worst);
}

}  // namespace flypath
