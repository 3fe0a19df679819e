#include "render/interrupt_signals.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/interrupt_cleanup.h"

namespace flypath {

namespace {

/// Whether an instance is alive, so that a second one is refused.
bool gActive = false;

}  // namespace

InterruptSignals::InterruptSignals() {
    // Two runs at once in one process would steal each other's signals: a
    // bug in flypath, not in its input.
    if (gActive) {
        throw InternalError(
            "a second render started while one was running (InterruptSignals is "
            "already active)");
    }
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
        throw Error(ExitCode::IoError,
                    std::string("cannot create the signal pipe: ") + std::strerror(errno));
    }
    readFd_.reset(fds[0]);
    writeFd_.reset(fds[1]);
    gActive = true;
    setInterruptPipe(fds[1]);
    // main installed the process's handler (core/interrupt_cleanup.h); a test calling
    // the library gets the same handler for the run's duration.
    installedHere_ = !interruptHandlingInstalled();
    if (installedHere_) {
        struct sigaction action {};
        action.sa_handler = flypathOnInterrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        ::sigaction(SIGINT, &action, &previousInt_);
        ::sigaction(SIGTERM, &action, &previousTerm_);
    }
}

InterruptSignals::~InterruptSignals() {
    if (installedHere_) {
        ::sigaction(SIGINT, &previousInt_, nullptr);
        ::sigaction(SIGTERM, &previousTerm_, nullptr);
    }
    // The handler lets go of the write end before the members close it.
    setInterruptPipe(-1);
    gActive = false;
}

int InterruptSignals::take() {
    int last = 0;
    unsigned char byte;
    while (::read(readFd_.get(), &byte, 1) == 1)
        last = byte;
    return last;
}

}  // namespace flypath
