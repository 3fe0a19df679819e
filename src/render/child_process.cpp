#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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

int openPidfd(pid_t pid) {
#ifdef SYS_pidfd_open
    const long fd = ::syscall(SYS_pidfd_open, pid, 0);
    return fd < 0 ? -1 : static_cast<int>(fd);
#else
    (void)pid;
    return -1;
#endif
}

// posix_spawn's attribute and file-action objects, destroyed on every path.
struct SpawnSetup {
    posix_spawnattr_t attributes;
    posix_spawn_file_actions_t actions;
    SpawnSetup() {
        posix_spawnattr_init(&attributes);
        posix_spawn_file_actions_init(&actions);
    }
    ~SpawnSetup() {
        posix_spawn_file_actions_destroy(&actions);
        posix_spawnattr_destroy(&attributes);
    }
    SpawnSetup(const SpawnSetup&) = delete;
    SpawnSetup& operator=(const SpawnSetup&) = delete;
};

}  // namespace

// posix_spawn rather than fork + exec: glibc starts the child with
// clone(CLONE_VM | CLONE_VFORK), so starting povray does not copy flypath's
// page tables (fork() of flypath with OpenImageIO's ~260 libraries mapped
// took 2-30 ms per child under strace on a busy machine), and no code of ours
// runs in a child that shares locks with the parent's threads.
ChildProcess::ChildProcess(const Spec& spec) {
    if (spec.argv.empty())
        throw Error(ExitCode::IoError, "no program to run");
    std::vector<char*> argv;
    for (const std::string& arg : spec.argv)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);

    if (!spec.workingDir.empty()) {
        std::error_code ec;
        if (!std::filesystem::is_directory(spec.workingDir, ec)) {
            throw Error(ExitCode::IoError, "cannot enter '" + spec.workingDir.string() +
                                               "': " + (ec ? ec.message() : "not a folder"));
        }
    }
    // The output file is opened here, so that failing to open it is an error
    // of its own; the child gets it as stdout and stderr.
    const std::string outputFile =
        spec.outputFile.empty() ? std::string("/dev/null") : spec.outputFile.string();
    const int output = ::open(outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (output < 0) {
        throw Error(ExitCode::IoError, "cannot open '" + outputFile + "': " + std::strerror(errno));
    }

    SpawnSetup setup;
    posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&setup.actions, output, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&setup.actions, output, STDERR_FILENO);
    if (!spec.workingDir.empty())
        posix_spawn_file_actions_addchdir_np(&setup.actions, spec.workingDir.c_str());

    // Its own process group; default dispositions for the signals flypath
    // handles or ignores, and an empty mask, whatever flypath inherited.
    sigset_t none;
    sigemptyset(&none);
    sigset_t defaults;
    sigemptyset(&defaults);
    for (const int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT})
        sigaddset(&defaults, sig);
    posix_spawnattr_setpgroup(&setup.attributes, 0);
    posix_spawnattr_setsigmask(&setup.attributes, &none);
    posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
    posix_spawnattr_setflags(
        &setup.attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

    pid_t pid = -1;
    const int failed =
        ::posix_spawnp(&pid, argv[0], &setup.actions, &setup.attributes, argv.data(), environ);
    ::close(output);
    if (failed != 0) {
        throw Error(ExitCode::IoError,
                    "cannot run '" + spec.argv[0] + "': " + std::strerror(failed));
    }
    pid_ = pid;
    pidfd_ = openPidfd(pid_);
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
