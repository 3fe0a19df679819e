#include "render/interrupt_signals.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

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
    if (gSignalPipe >= 0)
        throw std::logic_error("InterruptSignals is already active");
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
        throw std::runtime_error("cannot create the signal pipe");
    }
    readFd_ = fds[0];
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
    const int writeFd = gSignalPipe;
    gSignalPipe = -1;
    ::close(writeFd);
    ::close(readFd_);
}

int InterruptSignals::take() {
    int last = 0;
    unsigned char byte;
    while (::read(readFd_, &byte, 1) == 1)
        last = byte;
    return last;
}

}  // namespace flypath
