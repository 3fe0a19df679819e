#pragma once
/// Files closed after writing in one folder (inotify), so that the runner
/// learns when povray has written its image. POV-Ray 3.7 takes about 0.3 s to
/// shut down after that, polling with sleeps; a process in that state no
/// longer counts against -j, so the next frame starts at once instead of
/// leaving the core idle. Without inotify, nothing is reported and slots free
/// only when povray exits.

#include <filesystem>
#include <string>
#include <vector>

#include "core/unique_fd.h"

namespace flypath {

class ClosedFileWatch {
  public:
    /// Watches `dir` (which must exist); watches nothing when inotify fails.
    explicit ClosedFileWatch(const std::filesystem::path& dir);

    /// Readable (poll()) when files were closed; -1 when nothing is watched.
    int fd() const { return fd_.get(); }

    /// The names of the files closed since the last call.
    std::vector<std::string> take();

  private:
    UniqueFd fd_;
};

}  // namespace flypath
