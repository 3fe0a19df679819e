#include "render/failure_policy.h"

#include "core/messages.h"

#include <algorithm>

namespace flypath {

FailurePolicy::FailurePolicy(bool keepGoing, int framesToStop)
    : keepGoing_(keepGoing), framesToStop_(std::max(1, framesToStop)) {}

void FailurePolicy::frameSucceeded() {
    anySucceeded_ = true;
}

FailureVerdict FailurePolicy::frameFailed(int frame, bool sceneError,
                                          const std::vector<std::string>& errorLines) {
    FailureVerdict verdict;
    const auto same = std::find_if(seen_.begin(), seen_.end(), [&](const SeenError& e) {
        return !errorLines.empty() && e.lines == errorLines;
    });
    if (same != seen_.end()) {
        verdict.sameAsFrame = same->frame;
    } else if (!errorLines.empty()) {
        seen_.push_back({frame, errorLines});
    }
    if (anySucceeded_ || !sceneError) {
        leadingAlike_ = -1;  // the leading run of alike scene failures is over
    } else if (leadingAlike_ >= 0 && (leadingAlike_ == 0 || verdict.sameAsFrame >= 0)) {
        ++leadingAlike_;
    } else {
        leadingAlike_ = -1;
    }
    if (!keepGoing_ && leadingAlike_ >= framesToStop_) {
        verdict.stopRun = true;
        stopped_ = true;
    }
    return verdict;
}

std::string failurePolicyStopMessage(const FailurePolicy& policy) {
    return messageLine(MessageKind::Plain,
                       "stopped: the first " + std::to_string(policy.framesToStop()) +
                           " frames failed with the same error in the scene (shown above); fix "
                           "the scene, or pass --keep-going to render every frame anyway");
}

}  // namespace flypath
