#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "core/error.h"

namespace flypath {

std::string ExitStatus::describe() const {
    if (signaled) {
        const char* name = ::strsignal(signal);
        return "killed by signal " + std::to_string(signal) + " (" + (name ? name : "?") + ")";
    }
    return "exit code " + std::to_string(code);
}

namespace {

// Only async-signal-safe calls between fork and exec: the parent may have threads.
[[noreturn]] void execChild(char* const* argv, const char* workingDir, const char* outputFile,
                            int errorPipe, pid_t parent) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent)
        ::_exit(127);  // the parent died before prctl took effect
    // Children start with default signal dispositions and an empty mask.
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    ::sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);

    int stage = 0;  // which step failed, sent with errno
    const int input = ::open("/dev/null", O_RDONLY);
    const int output =
        ::open(outputFile[0] ? outputFile : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (input < 0 || output < 0) {
        stage = 1;
    } else if (::dup2(input, 0) < 0 || ::dup2(output, 1) < 0 || ::dup2(output, 2) < 0) {
        stage = 1;
    } else if (workingDir[0] && ::chdir(workingDir) != 0) {
        stage = 2;
    } else {
        ::execvp(argv[0], argv);
        stage = 3;
    }
    const int report[2] = {stage, errno};
    ssize_t ignored = ::write(errorPipe, report, sizeof report);
    (void)ignored;
    ::_exit(127);
}

int openPidfd(pid_t pid) {
#ifdef SYS_pidfd_open
    const long fd = ::syscall(SYS_pidfd_open, pid, 0);
    return fd < 0 ? -1 : static_cast<int>(fd);
#else
    (void)pid;
    return -1;
#endif
}

}  // namespace

ChildProcess::ChildProcess(const Spec& spec) {
    if (spec.argv.empty())
        throw Error(ExitCode::IoError, "no program to run");
    std::vector<char*> argv;
    for (const std::string& arg : spec.argv)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    const std::string workingDir = spec.workingDir.string();
    const std::string outputFile = spec.outputFile.string();

    int errorPipe[2];
    if (::pipe2(errorPipe, O_CLOEXEC) != 0) {
        throw Error(ExitCode::IoError, std::string("pipe: ") + std::strerror(errno));
    }
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0) {
        const int saved = errno;
        ::close(errorPipe[0]);
        ::close(errorPipe[1]);
        throw Error(ExitCode::IoError, std::string("fork: ") + std::strerror(saved));
    }
    if (pid_ == 0) {
        ::close(errorPipe[0]);
        execChild(argv.data(), workingDir.c_str(), outputFile.c_str(), errorPipe[1], parent);
    }
    ::close(errorPipe[1]);
    // Also set the group from the parent: whichever runs first, it is set
    // before anyone signals it.
    ::setpgid(pid_, pid_);
    pidfd_ = openPidfd(pid_);

    int report[2] = {0, 0};
    ssize_t got;
    do {
        got = ::read(errorPipe[0], report, sizeof report);
    } while (got < 0 && errno == EINTR);
    ::close(errorPipe[0]);
    if (got > 0) {
        wait();
        const std::string what = report[0] == 1   ? "cannot open '" + outputFile + "'"
                                 : report[0] == 2 ? "cannot enter '" + workingDir + "'"
                                                  : "cannot run '" + spec.argv[0] + "'";
        throw Error(ExitCode::IoError, what + ": " + std::strerror(report[1]));
    }
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0 && !finished_)
        stop(std::chrono::milliseconds(0));
    release();
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), pidfd_(other.pidfd_), finished_(other.finished_), status_(other.status_) {
    other.pid_ = -1;
    other.pidfd_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0 && !finished_)
            stop(std::chrono::milliseconds(0));
        release();
        pid_ = other.pid_;
        pidfd_ = other.pidfd_;
        finished_ = other.finished_;
        status_ = other.status_;
        other.pid_ = -1;
        other.pidfd_ = -1;
    }
    return *this;
}

void ChildProcess::release() {
    if (pidfd_ >= 0)
        ::close(pidfd_);
    pidfd_ = -1;
}

namespace {

bool reap(pid_t pid, int options, ExitStatus& status) {
    int raw = 0;
    rusage usage{};
    pid_t got;
    do {
        got = ::wait4(pid, &raw, options, &usage);
    } while (got < 0 && errno == EINTR);
    if (got == 0)
        return false;
    if (got < 0) {  // already reaped elsewhere (ECHILD): treat as gone
        status.signaled = false;
        status.code = -1;
        return true;
    }
    status.signaled = WIFSIGNALED(raw);
    status.signal = status.signaled ? WTERMSIG(raw) : 0;
    status.code = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    status.cpuSeconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    return true;
}

}  // namespace

bool ChildProcess::tryWait() {
    if (finished_ || pid_ <= 0)
        return true;
    finished_ = reap(pid_, WNOHANG, status_);
    return finished_;
}

void ChildProcess::wait() {
    if (finished_ || pid_ <= 0)
        return;
    finished_ = reap(pid_, 0, status_);
}

void ChildProcess::signal(int sig) {
    if (finished_ || pid_ <= 0)
        return;
    // The group reaches povray's own helper threads and anything it started.
    if (::kill(-pid_, sig) != 0)
        ::kill(pid_, sig);
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
    if (finished_ || pid_ <= 0)
        return;
    signal(SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    while (!tryWait() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!finished_) {
        signal(SIGKILL);
        wait();
    }
}

}  // namespace flypath
