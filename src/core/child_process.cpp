#include "core/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace flypath {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

bool isExecutableFile(const fs::path& file) {
    struct stat info {};
    return ::stat(file.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
           ::access(file.c_str(), X_OK) == 0;
}

}  // namespace

std::optional<fs::path> findExecutable(const std::string& name, const std::string& searchPath) {
    std::size_t begin = 0;
    while (begin <= searchPath.size()) {
        std::size_t end = searchPath.find(':', begin);
        if (end == std::string::npos)
            end = searchPath.size();
        const std::string dir = searchPath.substr(begin, end - begin);
        const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
        if (isExecutableFile(candidate))
            return candidate;
        begin = end + 1;
    }
    return std::nullopt;
}

std::optional<fs::path> findOnPath(const std::string& program) {
    if (program.find('/') != std::string::npos) {
        if (isExecutableFile(program))
            return fs::path(program);
        return std::nullopt;
    }
    const char* path = std::getenv("PATH");
    return findExecutable(program, path ? path : "/usr/local/bin:/usr/bin:/bin");
}

double ChildProcess::cpuSecondsSoFar() const {
    if (finished_)
        return status_.cpuSeconds;
    if (pid_ <= 0)
        return 0.0;
    char file[64];
    std::snprintf(file, sizeof file, "/proc/%d/stat", static_cast<int>(pid_));
    const int fd = ::open(file, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0.0;
    char text[1024];
    const ssize_t got = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (got <= 0)
        return 0.0;
    text[got] = '\0';
    // "pid (comm) state ..." with utime and stime the 14th and 15th fields;
    // comm may hold spaces and parentheses, so count from the last ')'.
    const char* at = std::strrchr(text, ')');
    if (!at)
        return 0.0;
    unsigned long utime = 0;
    unsigned long stime = 0;
    if (std::sscanf(at + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime,
                    &stime) != 2) {
        return 0.0;
    }
    return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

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

// A file descriptor closed on every path unless released.
struct Descriptor {
    int fd = -1;
    Descriptor() = default;
    ~Descriptor() {
        if (fd >= 0)
            ::close(fd);
    }
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    int release() {
        const int kept = fd;
        fd = -1;
        return kept;
    }
};

}  // namespace

// posix_spawn rather than fork + exec: glibc starts the child with
// clone(CLONE_VM | CLONE_VFORK), so starting povray does not copy flypath's
// page tables (fork() of flypath with OpenImageIO's ~260 libraries mapped
// took 2-30 ms per child under strace on a busy machine), and no code of ours
// runs in a child that shares locks with the parent's threads.
ChildProcess::ChildProcess(const Spec& spec) : ownGroup_(spec.ownProcessGroup) {
    if (spec.argv.empty())
        throw Error(ExitCode::IoError, "no program to run");
    std::vector<char*> argv;
    for (const std::string& arg : spec.argv)
        argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);

    if (!spec.workingDir.empty()) {
        std::error_code ec;
        if (!fs::is_directory(spec.workingDir, ec)) {
            throw Error(ExitCode::IoError, "cannot enter '" + spec.workingDir.string() +
                                               "': " + (ec ? ec.message() : "not a folder"));
        }
    }
    // The files are opened here, so that failing to open one is an error of
    // its own. Every descriptor of ours is closed on return; the ones the
    // object keeps are moved into it only once the child runs.
    Descriptor output;
    Descriptor input;  // the child's end of its stdin stream
    Descriptor ours;   // the parent's end
    Descriptor errors;
    const std::string outputFile =
        spec.outputFile.empty() ? std::string("/dev/null") : spec.outputFile.string();
    output.fd = ::open(outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (output.fd < 0) {
        throw Error(ExitCode::IoError, "cannot open '" + outputFile + "': " + std::strerror(errno));
    }
    if (spec.pipeInput) {
        // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a
        // child that stopped reading as an error instead of raising SIGPIPE.
        int ends[2];
        if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
            throw Error(ExitCode::IoError, "cannot create the input stream for '" + spec.argv[0] +
                                               "': " + std::strerror(errno));
        }
        ours.fd = ends[0];
        input.fd = ends[1];
    }
    if (spec.captureStderr) {
        std::string name = (fs::temp_directory_path() / "flypath-stderr-XXXXXX").string();
        errors.fd = ::mkostemp(name.data(), O_CLOEXEC);
        if (errors.fd < 0) {
            throw Error(ExitCode::IoError, "cannot create a file for the messages of '" +
                                               spec.argv[0] + "': " + std::strerror(errno));
        }
        ::unlink(name.c_str());  // anonymous: gone with the descriptor
    }

    SpawnSetup setup;
    if (spec.pipeInput) {
        posix_spawn_file_actions_adddup2(&setup.actions, input.fd, STDIN_FILENO);
    } else {
        posix_spawn_file_actions_addopen(&setup.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    }
    posix_spawn_file_actions_adddup2(&setup.actions, output.fd, STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&setup.actions, spec.captureStderr ? errors.fd : output.fd,
                                     STDERR_FILENO);
    if (!spec.workingDir.empty())
        posix_spawn_file_actions_addchdir_np(&setup.actions, spec.workingDir.c_str());

    // Default dispositions for the signals flypath handles or ignores, and an
    // empty mask, whatever flypath inherited.
    sigset_t none;
    sigemptyset(&none);
    sigset_t defaults;
    sigemptyset(&defaults);
    for (const int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT})
        sigaddset(&defaults, sig);
    short flags = POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF;
    if (spec.ownProcessGroup) {
        posix_spawnattr_setpgroup(&setup.attributes, 0);
        flags |= POSIX_SPAWN_SETPGROUP;
    }
    posix_spawnattr_setsigmask(&setup.attributes, &none);
    posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
    posix_spawnattr_setflags(&setup.attributes, flags);

    pid_t pid = -1;
    const int failed =
        ::posix_spawnp(&pid, argv[0], &setup.actions, &setup.attributes, argv.data(), environ);
    if (failed != 0) {
        throw Error(ExitCode::IoError,
                    "cannot run '" + spec.argv[0] + "': " + std::strerror(failed));
    }
    pid_ = pid;
    pidfd_ = openPidfd(pid_);
    inputFd_ = ours.release();
    stderrFd_ = errors.release();
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0 && !finished_)
        stop(std::chrono::milliseconds(0));
    release();
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_),
      pidfd_(other.pidfd_),
      inputFd_(other.inputFd_),
      stderrFd_(other.stderrFd_),
      ownGroup_(other.ownGroup_),
      finished_(other.finished_),
      status_(other.status_) {
    other.pid_ = -1;
    other.pidfd_ = -1;
    other.inputFd_ = -1;
    other.stderrFd_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0 && !finished_)
            stop(std::chrono::milliseconds(0));
        release();
        pid_ = other.pid_;
        pidfd_ = other.pidfd_;
        inputFd_ = other.inputFd_;
        stderrFd_ = other.stderrFd_;
        ownGroup_ = other.ownGroup_;
        finished_ = other.finished_;
        status_ = other.status_;
        other.pid_ = -1;
        other.pidfd_ = -1;
        other.inputFd_ = -1;
        other.stderrFd_ = -1;
    }
    return *this;
}

void ChildProcess::release() {
    closeInput();
    for (int* fd : {&pidfd_, &stderrFd_}) {
        if (*fd >= 0)
            ::close(*fd);
        *fd = -1;
    }
}

bool ChildProcess::writeInput(const void* data, std::size_t size) {
    const char* bytes = static_cast<const char*>(data);
    std::size_t sent = 0;
    while (sent < size) {
        if (inputFd_ < 0)
            return false;
        const ssize_t n = ::send(inputFd_, bytes + sent, size - sent, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        sent += static_cast<std::size_t>(n);
    }
    return true;
}

void ChildProcess::closeInput() {
    if (inputFd_ >= 0)
        ::close(inputFd_);
    inputFd_ = -1;
}

std::string ChildProcess::capturedStderr() const {
    std::string text;
    if (stderrFd_ < 0)
        return text;
    char buffer[4096];
    off_t at = 0;
    ssize_t n;
    while ((n = ::pread(stderrFd_, buffer, sizeof buffer, at)) > 0) {
        text.append(buffer, static_cast<std::size_t>(n));
        at += n;
    }
    return text;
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
    // The group reaches anything the child started (a shell's commands).
    if (!ownGroup_ || ::kill(-pid_, sig) != 0)
        ::kill(pid_, sig);
}

void ChildProcess::stop(std::chrono::milliseconds grace) {
    stopChildren({this}, grace);
}

bool waitForChildren(const std::vector<ChildProcess*>& children, Clock::time_point deadline) {
    for (;;) {
        std::vector<pollfd> fds;
        bool unpollable = false;
        for (ChildProcess* child : children) {
            if (child->tryWait())
                continue;
            if (child->exitFd() >= 0) {
                fds.push_back({child->exitFd(), POLLIN, 0});
            } else {
                unpollable = true;
            }
        }
        if (fds.empty() && !unpollable)
            return true;
        const Clock::time_point now = Clock::now();
        if (now >= deadline)
            return false;
        auto wait = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
        if (unpollable)  // no pidfd: look again every 10 ms
            wait = std::min(wait, std::chrono::milliseconds(10));
        // A signal (EINTR) only means looking again.
        ::poll(fds.data(), static_cast<nfds_t>(fds.size()), static_cast<int>(wait.count()));
    }
}

void stopChildren(const std::vector<ChildProcess*>& children, std::chrono::milliseconds grace) {
    for (ChildProcess* child : children)
        child->signal(SIGTERM);
    if (waitForChildren(children, Clock::now() + grace))
        return;
    for (ChildProcess* child : children)
        child->signal(SIGKILL);
    for (ChildProcess* child : children)
        child->wait();
}

}  // namespace flypath
