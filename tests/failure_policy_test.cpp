#include <catch2/catch.hpp>

#include "render/failure_policy.h"

using namespace flypath;

namespace {
const std::vector<std::string> kParseError{
    "File '/s/broken.pov' line 5: Parse Error: Expected 'object or directive'",
    "Fatal error in parser: Cannot parse input."};
const std::vector<std::string> kOtherError{"File '/s/broken.pov' line 9: Parse Error: other"};
}  // namespace

TEST_CASE("failure policy: the first frames failing alike in the scene stop the run",
          "[render][failure-policy]") {
    FailurePolicy policy(false);
    const FailureVerdict first = policy.frameFailed(4, true, kParseError);
    CHECK(first.sameAsFrame == -1);
    CHECK_FALSE(first.stopRun);
    const FailureVerdict second = policy.frameFailed(0, true, kParseError);
    CHECK(second.sameAsFrame == 4);
    CHECK_FALSE(second.stopRun);
    const FailureVerdict third = policy.frameFailed(1, true, kParseError);
    CHECK(third.sameAsFrame == 4);
    CHECK(third.stopRun);
    CHECK(policy.stopped());
    CHECK_THAT(failurePolicyStopMessage(policy),
               Catch::Contains("first 3 frames failed with the same error") &&
                   Catch::Contains("--keep-going"));
}

TEST_CASE("failure policy: --keep-going, a frame that renders, or different errors never stop",
          "[render][failure-policy]") {
    SECTION("keep going: repeats are still named, the run goes on") {
        FailurePolicy policy(true);
        for (int frame = 0; frame < 10; ++frame) {
            const FailureVerdict v = policy.frameFailed(frame, true, kParseError);
            CHECK_FALSE(v.stopRun);
            CHECK(v.sameAsFrame == (frame == 0 ? -1 : 0));
        }
        CHECK_FALSE(policy.stopped());
    }
    SECTION("a frame rendered first: the scene parses, failures are per frame") {
        FailurePolicy policy(false);
        policy.frameSucceeded();
        for (int frame = 1; frame < 10; ++frame)
            CHECK_FALSE(policy.frameFailed(frame, true, kParseError).stopRun);
    }
    SECTION("different errors among the first frames") {
        FailurePolicy policy(false);
        CHECK_FALSE(policy.frameFailed(0, true, kParseError).stopRun);
        CHECK(policy.frameFailed(1, true, kOtherError).sameAsFrame == -1);
        for (int frame = 2; frame < 10; ++frame)
            CHECK_FALSE(policy.frameFailed(frame, true, kParseError).stopRun);
    }
    SECTION("failures the scene is not blamed for (a crash, a timeout)") {
        FailurePolicy policy(false);
        for (int frame = 0; frame < 10; ++frame)
            CHECK_FALSE(policy.frameFailed(frame, false, {"log ends: killed"}).stopRun);
    }
    SECTION("a stop after N frames when asked") {
        FailurePolicy policy(false, 1);
        CHECK(policy.frameFailed(7, true, kParseError).stopRun);
    }
}
