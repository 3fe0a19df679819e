// Samples per second of orientation tracks: flypath's SQUAD with precomputed control
// points against GLM's per-sample glm::intermediate + glm::squad, slerp, and the
// spline (scipy's RotationSpline) and tcb tracks.
// Run: build/release/bin/bench_rotation

#include <benchmark/benchmark.h>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "rotation/orientation_track.h"
#include "rotation/rotation_spline.h"
#include "rotation/squad_control_points.h"

using namespace flypath;

namespace {

constexpr int kKeys = 64;
constexpr int kSamples = 4096;

struct Fixture {
    OrientationKeys keys;
    std::vector<Quat> aligned;
    std::vector<double> sampleTimes;  ///< random order: every lookup is a fresh search
    std::vector<double> frameTimes;   ///< in time order, as frames are sampled

    Fixture() {
        std::mt19937_64 rng(1985);
        std::normal_distribution<double> axis(0.0, 1.0);
        Quat q = identityQuat();
        for (int i = 0; i < kKeys; ++i) {
            keys.times.push_back(i);
            keys.rotations.push_back(q);
            q = quatFromAxisAngle(Vec3(axis(rng), axis(rng), axis(rng)), 0.8) * q;
        }
        aligned = alignHemispheres(keys.rotations);
        std::uniform_real_distribution<double> t(0.0, kKeys - 1.0);
        for (int i = 0; i < kSamples; ++i)
            sampleTimes.push_back(t(rng));
        frameTimes = sampleTimes;
        std::sort(frameTimes.begin(), frameTimes.end());
    }

    /// GLM's way: find the segment, compute both control points, then glm::squad.
    Quat glmSample(double t) const {
        const auto it = std::upper_bound(keys.times.begin(), keys.times.end(), t);
        const std::size_t i = std::min<std::size_t>(
            static_cast<std::size_t>(it - keys.times.begin()) - 1, aligned.size() - 2);
        const Quat& q0 = aligned[i];
        const Quat& q1 = aligned[i + 1];
        const Quat s0 = i == 0 ? q0 : glm::intermediate(aligned[i - 1], q0, q1);
        const Quat s1 = i + 2 >= aligned.size() ? q1 : glm::intermediate(q0, q1, aligned[i + 2]);
        const double h = (t - keys.times[i]) / (keys.times[i + 1] - keys.times[i]);
        return glm::squad(q0, q1, s0, s1, h);
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

/// The benchmark compares equal work: both paths must give the same rotations.
void checkSameAnswers() {
    const Fixture& f = fixture();
    const auto track = makeOrientationTrack(OrientationMode::Squad, f.keys);
    double worst = 0.0;
    for (double t : f.sampleTimes) {
        const Quat a = track->at(t), b = f.glmSample(t);
        const double d = std::max(
            {std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
        worst = std::max(worst, d);
    }
    std::printf("largest component difference flypath vs GLM SQUAD: %.3g\n", worst);
    if (worst > 1e-12) {
        std::fprintf(stderr, "flypath and GLM SQUAD disagree (%.3g > 1e-12)\n", worst);
        std::exit(1);
    }
}

/// Argument 0: sample times in random order, so every lookup is a fresh binary search;
/// 1: in time order, as flypath samples frames.
const std::vector<double>& timesFor(const benchmark::State& state) {
    return state.range(0) == 0 ? fixture().sampleTimes : fixture().frameTimes;
}

void trackBenchmark(benchmark::State& state, OrientationMode mode) {
    const auto track = makeOrientationTrack(mode, fixture().keys);
    const std::vector<double>& times = timesFor(state);
    for (auto _ : state) {
        for (double t : times)
            benchmark::DoNotOptimize(track->at(t));
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
}

void BM_FlypathSquad(benchmark::State& state) {
    trackBenchmark(state, OrientationMode::Squad);
}
BENCHMARK(BM_FlypathSquad)->ArgName("in_order")->Arg(0)->Arg(1);

void BM_FlypathSquadTimed(benchmark::State& state) {
    trackBenchmark(state, OrientationMode::SquadTimed);
}
BENCHMARK(BM_FlypathSquadTimed)->ArgName("in_order")->Arg(0)->Arg(1);

/// The tracks built by their own functions (not OrientationMode values).
void builtTrackBenchmark(benchmark::State& state, const OrientationTrack& track) {
    const std::vector<double>& times = timesFor(state);
    for (auto _ : state) {
        for (double t : times)
            benchmark::DoNotOptimize(track.at(t));
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
}

void BM_FlypathSpline(benchmark::State& state) {
    builtTrackBenchmark(state, *makeSplineTrack(fixture().keys));
}
BENCHMARK(BM_FlypathSpline)->ArgName("in_order")->Arg(0)->Arg(1);

void BM_FlypathTcb(benchmark::State& state) {
    // Varied parameters: the cost does not depend on them, the control points do.
    std::vector<TcbParameters> tcb(fixture().keys.times.size());
    for (std::size_t i = 0; i < tcb.size(); ++i)
        tcb[i] = {0.1 * static_cast<double>(i % 5) - 0.2, 0.0, 0.05 * static_cast<double>(i % 3)};
    builtTrackBenchmark(state, *makeTcbTrack(fixture().keys, tcb));
}
BENCHMARK(BM_FlypathTcb)->ArgName("in_order")->Arg(0)->Arg(1);

void BM_GlmIntermediateAndSquad(benchmark::State& state) {
    const Fixture& f = fixture();
    const std::vector<double>& times = timesFor(state);
    for (auto _ : state) {
        for (double t : times)
            benchmark::DoNotOptimize(f.glmSample(t));
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
}
BENCHMARK(BM_GlmIntermediateAndSquad)->ArgName("in_order")->Arg(0)->Arg(1);

void BM_FlypathSlerpTrack(benchmark::State& state) {
    trackBenchmark(state, OrientationMode::Slerp);
}
BENCHMARK(BM_FlypathSlerpTrack)->ArgName("in_order")->Arg(0)->Arg(1);

void BM_Slerp(benchmark::State& state) {
    const Fixture& f = fixture();
    std::size_t i = 0;
    for (auto _ : state) {
        for (double t : f.sampleTimes) {
            benchmark::DoNotOptimize(slerp(f.aligned[i], f.aligned[i + 1], t / kKeys));
            i = (i + 1) % (f.aligned.size() - 1);
        }
    }
    state.SetItemsProcessed(state.iterations() * kSamples);
}
BENCHMARK(BM_Slerp);

}  // namespace

int main(int argc, char** argv) {
    checkSameAnswers();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
