#pragma once
/// SIGINT and SIGTERM as something a poll() loop can wait for.
///
/// The process's handler (core/interrupt_cleanup.h) writes the signal number into
/// this self-pipe (write() is async-signal-safe); the runner polls the read end next
/// to its children. While one is alive, the command stops on its own: the handler
/// gives it kInterruptGraceSeconds before it ends the process itself.

#include <csignal>

#include "core/unique_fd.h"

namespace flypath {

/// While alive, SIGINT and SIGTERM are caught (the previous handlers are
/// restored on destruction). At most one instance at a time: a second one
/// throws InternalError (a bug in flypath); a failure to make the pipe throws
/// Error(IoError).
class InterruptSignals {
  public:
    InterruptSignals();
    ~InterruptSignals();
    InterruptSignals(const InterruptSignals&) = delete;
    InterruptSignals& operator=(const InterruptSignals&) = delete;

    /// Readable once a signal has arrived.
    int fd() const { return readFd_.get(); }
    /// Drains the pipe; returns the last signal received, or 0 if none.
    int take();

  private:
    UniqueFd readFd_;
    UniqueFd writeFd_;  ///< the pipe's write end, which the handler writes to
    bool installedHere_ = false;
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
};

}  // namespace flypath
