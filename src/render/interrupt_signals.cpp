#include "render/interrupt_signals.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"

namespace flypath {

namespace {

// The self-pipe's write end: all that the handler may touch (see the header).
volatile std::sig_atomic_t gSignalPipe = -1;

extern "C" void onInterrupt(int signal) {
    const int savedErrno = errno;
    const unsigned char byte = static_cast<unsigned char>(signal);
    if (gSignalPipe >= 0) {
        ssize_t ignored = ::write(gSignalPipe, &byte, 1);
        (void)ignored;
    }
    errno = savedErrno;
}

}  // namespace

InterruptSignals::InterruptSignals() {
    // Two runs at once in one process would steal each other's signals: a
    // bug in flypath, not in its input.
    if (gSignalPipe >= 0) {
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
    gSignalPipe = fds[1];
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &action, &previousInt_);
    ::sigaction(SIGTERM, &action, &previousTerm_);
}

InterruptSignals::~InterruptSignals() {
    ::sigaction(SIGINT, &previousInt_, nullptr);
    ::sigaction(SIGTERM, &previousTerm_, nullptr);
    // The handler lets go of the write end before the members close it.
    gSignalPipe = -1;
}

int InterruptSignals::take() {
    int last = 0;
    unsigned char byte;
    while (::read(readFd_.get(), &byte, 1) == 1)
        last = byte;
    return last;
}

}  // namespace flypath
