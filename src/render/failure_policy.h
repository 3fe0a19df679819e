#pragma once
/// When failing frames stop a run: a scene that does not parse fails every
/// frame the same way, so once the first frames of a run have all failed with
/// the same error in the scene, the run stops and the error is reported once
/// (`--keep-going` renders every frame anyway). Within any run, a failure that
/// repeats an earlier frame's error is reported in one line naming that frame.
///
/// The render runner feeds each finished frame to the policy in the order the
/// frames finish and acts on its verdict; the policy itself knows nothing of
/// processes or logs.

#include <string>
#include <vector>

namespace flypath {

/// How many frames, the first to finish in a run and all failing with the
/// same scene error, stop it.
inline constexpr int kRepeatedSceneFailuresToStop = 3;

/// What the runner does with a failed frame.
struct FailureVerdict {
    /// The frame failed with the same error lines as `sameAsFrame` (>= 0): say
    /// so in one line instead of repeating them.
    int sameAsFrame = -1;
    /// Start no further frame: the first frames all failed alike in the scene.
    bool stopRun = false;
};

class FailurePolicy {
  public:
    /// `keepGoing`: never stop the run (`--keep-going`); repeats are still
    /// reported in one line. `framesToStop` >= 1.
    explicit FailurePolicy(bool keepGoing, int framesToStop = kRepeatedSceneFailuresToStop);

    /// A frame finished without failing: from now on the scene renders, and
    /// failures no longer stop the run.
    void frameSucceeded();
    /// A frame failed. `sceneError`: POV-Ray blamed the scene (a parse error or
    /// a refused file), so another attempt would fail alike; `errorLines` are
    /// its error messages, which tell two failures apart.
    FailureVerdict frameFailed(int frame, bool sceneError,
                               const std::vector<std::string>& errorLines);

    /// True once a verdict has stopped the run.
    bool stopped() const { return stopped_; }
    /// How many frames failed alike before the run stopped (the message's figure).
    int framesToStop() const { return framesToStop_; }

  private:
    struct SeenError {
        int frame;
        std::vector<std::string> lines;
    };
    bool keepGoing_;
    int framesToStop_;
    bool anySucceeded_ = false;
    bool stopped_ = false;
    int leadingAlike_ = 0;  ///< failures alike since the start, none succeeding
    std::vector<SeenError> seen_;
};

/// The line printed when the policy stopped a run: what happened and how to go on.
std::string failurePolicyStopMessage(const FailurePolicy& policy);

}  // namespace flypath
