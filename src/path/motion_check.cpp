#include "path/motion_check.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "core/number_format.h"
#include "path/sampling.h"
#include "path/shake.h"

namespace flypath {
namespace {

/// Evenly spaced bank samples a segment, its key ends included: the bank follows the
/// lateral acceleration, spread over +-0.1 s, so it has no narrow peaks between keys.
constexpr int kBankSamples = 32;

}  // namespace

void addMotionFigures(const CameraPath& path, PathReport& report) {
    const bool unoriented = std::any_of(path.keys.begin(), path.keys.end(),
                                        [](const Keyframe& k) { return !k.hasOrientation; });
    report.showsBank = path.orientation == OrientationMode::Follow && path.follow.bank > 0.0;
    if (report.showsBank || unoriented) {
        const PathSampler follow(path, OrientationMode::Follow);
        for (SegmentReport& s : report.segments) {
            if (unoriented) {
                s.rotationDegrees =
                    degrees(angleBetween(follow.poseAt(s.start).orientation,
                                         follow.poseAt(s.start + s.duration).orientation));
            }
            if (!report.showsBank)
                continue;
            for (int j = 0; j <= kBankSamples; ++j) {
                const double bank = follow.bankDegrees(s.start + s.duration * j / kBankSamples);
                if (std::abs(bank) > std::abs(s.peakBankDegrees))
                    s.peakBankDegrees = bank;
            }
        }
    }
    if (path.shake.rotationDegrees > 0.0)
        report.shakeDegreesPerSecond = CameraShake(path.shake).rmsAngularSpeedDegrees();
}

void printMotionNotes(std::ostream& out, const CameraPath& path, const PathReport& report) {
    if (report.showsBank) {
        out << "(bank deg: the largest bank of each segment under follow, + towards the "
               "camera's right; max_bank "
            << shortNumber(path.follow.maxBankDegrees) << ")\n";
    }
    if (!path.shake.active())
        return;
    out << "shake: " << shortNumber(path.shake.rotationDegrees) << " deg and "
        << shortNumber(path.shake.position) << " units RMS around "
        << shortNumber(path.shake.frequency) << " Hz (seed " << path.shake.seed << "), adding "
        << fixedNumber(report.shakeDegreesPerSecond, 1)
        << " deg/s RMS angular speed to every mode (not in the columns above)\n";
}

}  // namespace flypath
