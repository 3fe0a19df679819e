// `spline`: scipy's RotationSpline, checked against scipy's own output, and C2 at keys.

#include <catch2/catch.hpp>

#include <map>
#include <random>

#include "path/path_file.h"
#include "rotation/orientation_track.h"
#include "rotation/rotation_spline.h"
#include "test_support.h"

using namespace flypath;
using Catch::Matchers::WithinAbs;
using flypath::test::rotationDistanceDegrees;
using Side = OrientationTrack::Side;

namespace {

struct ReferenceCase {
    OrientationKeys keys;
    std::vector<double> sampleTimes;
    std::vector<Quat> samples;
};

/// tests/data/spline-scipy.csv (tests/data/make_spline_reference.py), by case.
std::map<int, ReferenceCase> readSplineReference() {
    std::map<int, ReferenceCase> cases;
    for (const auto& row : flypath::test::readCsv(FLYPATH_TEST_DATA_DIR "/spline-scipy.csv")) {
        REQUIRE(row.size() == 7);
        ReferenceCase& c = cases[std::stoi(row[0])];
        const double t = std::stod(row[2]);
        const Quat q(std::stod(row[3]), std::stod(row[4]), std::stod(row[5]), std::stod(row[6]));
        if (row[1] == "key") {
            c.keys.times.push_back(t);
            c.keys.rotations.push_back(q);
        } else {
            c.sampleTimes.push_back(t);
            c.samples.push_back(q);
        }
    }
    return cases;
}

}  // namespace

TEST_CASE("spline agrees with scipy's RotationSpline to 1e-9 degrees", "[spline][scipy]") {
    const auto cases = readSplineReference();
    REQUIRE(cases.size() == 15);
    double worst = 0.0;
    std::size_t samples = 0;
    for (const auto& [id, c] : cases) {
        INFO("case " << id << " (" << c.keys.times.size() << " keys)");
        REQUIRE(c.samples.size() >= 40);
        const auto track = makeSplineTrack(c.keys);
        for (std::size_t j = 0; j < c.samples.size(); ++j) {
            const double error = rotationDistanceDegrees(track->at(c.sampleTimes[j]), c.samples[j]);
            worst = std::max(worst, error);
            ++samples;
            CHECK_THAT(error, WithinAbs(0.0, 1e-9));
        }
    }
    INFO("worst " << worst << " degrees over " << samples << " samples");
    CHECK(samples > 500);
}

TEST_CASE("spline is C2 at keys: angular velocity and acceleration agree from both sides",
          "[spline]") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> interval(0.2, 2.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    OrientationKeys keys;
    double t = 0.0;
    Quat q = flypath::test::randomRotation(rng);
    for (int i = 0; i < 9; ++i) {
        keys.times.push_back(t);
        keys.rotations.push_back(q);
        t += interval(rng);
        q = quatFromAxisAngle(Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(1e-3), 1.5 * unit(rng)) *
            q;
    }
    const auto spline = makeSplineTrack(keys);
    const auto timed = makeOrientationTrack(OrientationMode::SquadTimed, keys);
    double largestTimedJump = 0.0;
    for (std::size_t i = 1; i + 1 < keys.times.size(); ++i) {
        const double ti = keys.times[i];
        INFO("key " << i);
        CHECK(rotationDistanceDegrees(spline->at(ti), keys.rotations[i]) < 1e-9);
        const Vec3 wb = spline->angularVelocity(ti, Side::Before);
        const Vec3 wa = spline->angularVelocity(ti, Side::After);
        CHECK(glm::distance(wb, wa) <= 1e-6 * glm::length(wb));
        const Vec3 ab = spline->angularAcceleration(ti, Side::Before);
        const Vec3 aa = spline->angularAcceleration(ti, Side::After);
        INFO("acceleration before " << glm::length(ab) << " after " << glm::length(aa));
        CHECK(glm::length(ab) > 0.1);
        CHECK(glm::distance(ab, aa) <= 1e-3 * glm::length(ab));
        // squad-timed is only C1: its acceleration jumps (so the check above can fail).
        const Vec3 tb = timed->angularAcceleration(ti, Side::Before);
        const Vec3 ta = timed->angularAcceleration(ti, Side::After);
        largestTimedJump = std::max(largestTimedJump, glm::distance(tb, ta) / glm::length(tb));
    }
    CHECK(largestTimedJump > 0.05);
}

TEST_CASE("spline with two keys is slerp, negated keys change nothing", "[spline]") {
    OrientationKeys keys;
    keys.times = {0.5, 2.0};
    keys.rotations = {quatFromAxisAngle(Vec3(1, 2, 3), 0.3),
                      quatFromAxisAngle(Vec3(-1, 0, 2), 2.0)};
    const auto spline = makeSplineTrack(keys);
    const auto slerped = makeOrientationTrack(OrientationMode::Slerp, keys);
    for (double t = 0.5; t <= 2.0; t += 0.05)
        CHECK(rotationDistanceDegrees(spline->at(t), slerped->at(t)) < 1e-9);

    std::mt19937_64 rng(5);
    OrientationKeys more;
    more.times = {0.0, 0.4, 1.5, 1.7, 3.0};
    for (std::size_t i = 0; i < more.times.size(); ++i)
        more.rotations.push_back(flypath::test::randomRotation(rng));
    const auto reference = makeSplineTrack(more);
    more.rotations[2] = -more.rotations[2];
    more.rotations[4] = -more.rotations[4];
    const auto flipped = makeSplineTrack(more);
    for (double t = 0.0; t <= 3.0; t += 0.01)
        CHECK(rotationDistanceDegrees(reference->at(t), flipped->at(t)) < 1e-9);
}

TEST_CASE("spline has no solution where scipy's iteration for its rates diverges", "[spline]") {
    // Every scipy reference case has one.
    for (const auto& [id, c] : readSplineReference()) {
        INFO("case " << id);
        CHECK(splineSolvable(c.keys));
    }
    // Turns of 100-160 degrees in 0.05 s beside 1 s segments: scipy 1.10's rates reach
    // 1e170 rad/s, and the track's would give NaN.
    const CameraPath path = loadPathFileOrThrow(FLYPATH_TEST_DATA_DIR "/path/spline-diverges.yaml");
    const OrientationKeys keys = orientationKeys(path);
    CHECK_FALSE(splineSolvable(keys, trackEnds(path)));
    // The same turns a second apart each have one.
    OrientationKeys even = keys;
    for (std::size_t i = 0; i < even.times.size(); ++i)
        even.times[i] = static_cast<double>(i);
    CHECK(splineSolvable(even, trackEnds(path)));
}

namespace {

struct SolvabilityCase {
    ReferenceCase reference;
    bool solved = false;     ///< scipy returned finite samples and rates that do not explode
    double rateRatio = 0.0;  ///< scipy's largest key rate over the fastest mean segment rate
};

/// tests/data/spline-scipy-solvability.csv (tests/data/make_spline_solvability_reference.py):
/// 240 random key sets of issue 22's kind, 60 harsh ones, then the keys of the three files
/// known to diverge.
std::map<int, SolvabilityCase> readSolvabilityReference() {
    std::map<int, SolvabilityCase> cases;
    for (const auto& row :
         flypath::test::readCsv(FLYPATH_TEST_DATA_DIR "/spline-scipy-solvability.csv")) {
        REQUIRE(row.size() == 7);
        SolvabilityCase& c = cases[std::stoi(row[0])];
        const double t = std::stod(row[2]);
        const Quat q(std::stod(row[3]), std::stod(row[4]), std::stod(row[5]), std::stod(row[6]));
        if (row[1] == "key") {
            c.reference.keys.times.push_back(t);
            c.reference.keys.rotations.push_back(q);
        } else if (row[1] == "sample") {
            c.reference.sampleTimes.push_back(t);
            c.reference.samples.push_back(q);
        } else {
            c.solved = row[1] == "solved";
            c.rateRatio = t;
        }
    }
    return cases;
}

}  // namespace

TEST_CASE("spline refuses exactly where scipy's RotationSpline fails or its rates explode",
          "[spline][scipy]") {
    const auto cases = readSolvabilityReference();
    REQUIRE(cases.size() == 303);
    double worst = 0.0, worstIssueKind = 0.0;
    std::size_t samples = 0, solved = 0, refused = 0, issueKindSolved = 0;
    for (const auto& [id, c] : cases) {
        INFO("case " << id << " (" << c.reference.keys.times.size() << " keys, scipy "
                     << (c.solved ? "solves" : "fails") << ", rate ratio " << c.rateRatio << ")");
        CHECK(splineSolvable(c.reference.keys) == c.solved);
        if (!c.solved) {
            ++refused;
            continue;
        }
        ++solved;
        issueKindSolved += id < 240 ? 1 : 0;
        REQUIRE(!c.reference.samples.empty());
        const auto track = makeSplineTrack(c.reference.keys);
        for (std::size_t j = 0; j < c.reference.samples.size(); ++j) {
            const double error = rotationDistanceDegrees(track->at(c.reference.sampleTimes[j]),
                                                         c.reference.samples[j]);
            worst = std::max(worst, error);
            if (id < 240)
                worstIssueKind = std::max(worstIssueKind, error);
            ++samples;
            CHECK_THAT(error, WithinAbs(0.0, 1e-9));
        }
    }
    INFO("worst " << worst << " degrees (" << worstIssueKind << " on issue 22's kind) over "
                  << samples << " samples of " << solved << " solved sets; " << refused
                  << " refused");
    // scipy solves every key set of issue 22's kind; the three files diverge.
    CHECK(issueKindSolved == 240);
    for (int id : {300, 301, 302})
        CHECK_FALSE(cases.at(id).solved);
    CHECK(refused >= 3);
    CHECK(samples > 2000);
}

TEST_CASE("spline has no solution for the three files known to diverge", "[spline]") {
    const auto cases = readSolvabilityReference();
    int id = 300;
    for (const char* file : {FLYPATH_TEST_DATA_DIR "/path/spline-diverges.yaml",
                             FLYPATH_TEST_DATA_DIR "/path/spline-diverges-own.yaml",
                             FLYPATH_SOURCE_DIR "/fuzz/regressions/path_loader/spline-diverges"}) {
        INFO(file);
        // The file's keys, whatever its own mode says of them (-own.yaml asks for spline).
        const PathLoadResult loaded = loadPathFile(file);
        const OrientationKeys keys = orientationKeys(loaded.path);
        const OrientationKeys& reference = cases.at(id++).reference.keys;
        REQUIRE(keys.times.size() == reference.times.size());
        for (std::size_t i = 0; i < keys.times.size(); ++i) {
            CHECK(keys.times[i] == reference.times[i]);
            CHECK(rotationDistanceDegrees(keys.rotations[i], reference.rotations[i]) < 1e-9);
        }
        CHECK_FALSE(splineSolvable(keys, trackEnds(loaded.path)));
    }
}
