#pragma once
/// SIGINT and SIGTERM as something a poll() loop can wait for.
///
/// The one piece of global state in the renderer, because a signal handler
/// can reach nothing else: the write end of a self-pipe. The handler writes
/// the signal number into it (write() is async-signal-safe) and does nothing
/// else; the runner polls the read end next to its children.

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
    UniqueFd writeFd_;  ///< gSignalPipe's descriptor, owned here
    struct sigaction previousInt_ {};
    struct sigaction previousTerm_ {};
};

}  // namespace flypath
