#include "report/path_motion.h"

#include <string>

namespace flypath {

MotionSource motionSource(const PathSampler& sampler) {
    MotionSource source;
    source.name = std::string(toString(sampler.mode()));
    source.orientation = [&sampler](double t) { return sampler.poseAt(t).orientation; };
    source.angularVelocity = [&sampler](double t) { return sampler.angularVelocity(t); };
    source.angularAcceleration = [&sampler](double t) { return sampler.angularAcceleration(t); };
    return source;
}

MotionReport measurePathMotion(const CameraPath& path, const std::vector<OrientationMode>& modes) {
    std::vector<PathSampler> samplers;
    samplers.reserve(modes.size());
    for (OrientationMode mode : modes)
        samplers.emplace_back(path, mode);
    std::vector<MotionSource> sources;
    for (const PathSampler& s : samplers)
        sources.push_back(motionSource(s));

    const int n = frameCount(path);
    std::vector<int> frames(static_cast<std::size_t>(n));
    std::vector<double> times(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        frames[static_cast<std::size_t>(i)] = i;
        times[static_cast<std::size_t>(i)] = frameTime(path, i);
    }
    std::vector<double> keyTimes;
    for (const Keyframe& k : path.keys)
        keyTimes.push_back(k.time);
    return measureMotion(sources, frames, times, std::move(keyTimes));
}

}  // namespace flypath
