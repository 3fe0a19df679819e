#pragma once
/// Progress output of a render: a redrawn bar on a terminal, one line per
/// frame elsewhere, and failure reports in either case.

#include <chrono>
#include <iosfwd>
#include <string>

#include "render/render_runner.h"

namespace flypath {

class RenderProgress {
  public:
    RenderProgress(ProgressStyle style, std::ostream& out, std::ostream& err);

    /// `toRun` frames will be rendered (or reused); `unchanged` are skipped.
    void begin(int toRun, int unchanged);
    /// A frame finished: rendered, reused or failed (failures also go to err).
    void frameDone(const FrameResult& result);
    /// A frame failed once and runs again (always reported, except Quiet).
    void frameRetried(const FrameResult& result);
    /// Redraws the bar (frames per second and ETA move on); at most 4 times a second.
    void tick();
    /// Ends the bar's line.
    void end();

  private:
    void drawBar(bool force);
    void clearBar();
    ProgressStyle style_;
    std::ostream& out_;
    std::ostream& err_;
    int total_ = 0;
    int done_ = 0;
    bool barShown_ = false;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point lastDraw_;
};

/// The failure report of one frame: the frame, povray's exit status, the log
/// and the first error lines, e.g.
///   flypath: frame 7 failed: povray exit code 1 (log: out/x/logs/frame_0007.log)
///     File 'scenes/bad.pov' line 3: Parse Error: ...
std::string describeFailure(const FrameResult& result);

}  // namespace flypath
